// GLSL 1.30 5.4.2 "Vector and Matrix Constructors": a vector constructor needs enough components to initialize every component (or one scalar): invalid.
#version 130
out vec4 color;
void main() { vec3 v = vec3(1.0, 2.0); color = vec4(v, 1.0); }
