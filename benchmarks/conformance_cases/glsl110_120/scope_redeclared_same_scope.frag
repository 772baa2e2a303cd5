// GLSL 1.10 §4.2 Scoping: within one compilation unit a variable with the same name cannot be re-declared in the same scope.
// Expected: fail.
#version 110
void main() {
    float x = 1.0;
    float x = 2.0;
    gl_FragColor = vec4(x);
}
