// GLSL 1.50 4.3.5 "Uniform": a uniform may have an initializer (its link-time value): valid.
#version 150
uniform vec3 tint = vec3(0.7, 0.7, 0.2);
out vec4 color;
void main() { color = vec4(tint, 1.0); }
