// GLSL 1.10 §3.3 Preprocessor: a macro redefined with another replacement list is ill-formed, as in C++ (no #version: version 110, 3.3).
// Expected: fail.
#define SCALE 1.0
#define SCALE 2.0
void main() {
    gl_FragColor = vec4(SCALE);
}
