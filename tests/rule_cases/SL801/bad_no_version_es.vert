// No #version, and the file speaks ES: glslang reads it as GLSL ES 1.00, the driver as
// GLSL 1.10, where lowp is no keyword, and the host that ships such a file prepends its own
// #version: the driver's rejection is a warning.
attribute lowp vec4 position; // expect: SL801
void main() {
    gl_Position = position;
}
