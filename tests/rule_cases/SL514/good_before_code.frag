#version 150
// #extension in a comment is none
#extension GL_ARB_explicit_attrib_location : enable
#ifdef GL_ARB_texture_rectangle
#extension GL_ARB_texture_rectangle : enable
#endif
/*
#extension GL_ARB_texture_rectangle : enable
*/
out vec4 color;
void main() {
    color = vec4(1.0);
}
