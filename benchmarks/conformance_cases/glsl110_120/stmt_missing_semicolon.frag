// GLSL 1.10 §9 Shading Language Grammar: a declaration ends with a semicolon.
// Expected: fail.
#version 110
void main() {
    float a = 1.0
    gl_FragColor = vec4(a);
}
