#version 330
out vec4 color;
#extension GL_ARB_explicit_attrib_location : enable
void main() {
    color = vec4(1.0);
}
