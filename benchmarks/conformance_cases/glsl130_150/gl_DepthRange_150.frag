// GLSL 1.50 7.5 "Built-In Uniform State": gl_DepthRange stays in core: valid.
#version 150
out vec4 color;
void main() { color = vec4(gl_DepthRange.near, gl_DepthRange.far, gl_DepthRange.diff, 1.0); }
