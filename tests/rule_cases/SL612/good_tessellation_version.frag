#version 400 core
// GLSL 4.00 adds blocks sized by layouts of their own: the rule stops at 3.30
uniform Transform {
    mat4 m;
} transforms[2];
out vec4 color;
void main() {
    color = transforms[1].m[0];
}
