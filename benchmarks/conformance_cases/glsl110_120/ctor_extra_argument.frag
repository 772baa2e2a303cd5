// GLSL 1.10 §5.4.2 Vector and Matrix Constructors: it is an error to provide extra arguments beyond the last used argument.
// Expected: fail.
#version 110
void main() {
    vec2 v = vec2(1.0, 2.0, 3.0);
    gl_FragColor = vec4(v, 0.0, 1.0);
}
