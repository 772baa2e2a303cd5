// GLSL 1.10 §4.3.2 Const: it is an error to write to a const variable outside of its declaration.
// Expected: fail.
#version 110
const float k = 1.0;
void main() {
    k = 2.0;
    gl_FragColor = vec4(k);
}
