// GLSL 1.10 §4.3.2 Const: initializers for const declarations must be formed from literal values, other const variables and expressions of them; a uniform is none.
// Expected: fail.
#version 110
uniform float u;
void main() {
    const float k = u * 2.0;
    gl_FragColor = vec4(k);
}
