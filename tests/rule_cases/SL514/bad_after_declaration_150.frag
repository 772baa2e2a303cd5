#version 150
out vec4 color;
#extension GL_ARB_explicit_attrib_location : enable // expect: SL514
void main() {
    color = vec4(1.0);
}
