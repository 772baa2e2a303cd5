// GLSL 1.10 §3.3 Preprocessor: any directive not listed makes the implementation treat the shader as ill-formed.
// Expected: fail.
#version 110
#foo bar
void main() {
    gl_FragColor = vec4(1.0);
}
