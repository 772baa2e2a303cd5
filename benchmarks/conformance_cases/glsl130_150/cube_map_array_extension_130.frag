// GLSL 1.30 3.3 #extension require with GL_ARB_texture_cube_map_array: samplerCubeArray: valid.
#version 130
#extension GL_ARB_texture_cube_map_array : require
uniform samplerCubeArray s;
out vec4 color;
void main() { color = texture(s, vec4(1.0, 0.0, 0.0, 2.0)); }
