// GLSL 1.10 §4.1.9 Arrays: an array may be declared without a size and later redeclared with a size of the same type.
// Expected: pass.
#version 110
uniform vec4 colors[];
uniform vec4 colors[4];
uniform int which;
void main() {
    gl_FragColor = colors[which];
}
