// GLSL 1.40 4.3.5.2 "Uniform Block Layout Qualifiers": std140 and row_major on a block and a member: valid.
#version 140
layout(std140) uniform;
layout(std140, row_major) uniform Params { layout(column_major) mat4 m; vec4 tint; };
out vec4 color;
void main() { color = m * tint; }
