// GLSL 1.10 §4.3 Type Qualifiers: global variables can use only one of const, attribute, uniform, varying.
// Expected: fail.
#version 110
const uniform float k = 1.0;
void main() {
    gl_FragColor = vec4(k);
}
