// GLSL 1.10 §5.2 Array Subscripting: arrays have only the subscript operator; the length method is GLSL 1.20.
// Expected: fail.
#version 110
uniform vec4 colors[3];
void main() {
    gl_Position = vec4(float(colors.length()));
}
