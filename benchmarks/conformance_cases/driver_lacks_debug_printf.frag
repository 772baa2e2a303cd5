#version 450
#extension GL_EXT_debug_printf : require
out vec4 c;
void main() {
    c = vec4(1.0);
}
