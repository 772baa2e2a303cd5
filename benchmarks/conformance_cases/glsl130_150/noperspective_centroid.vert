// GLSL 1.30 4.3.7 "Interpolation": noperspective centroid out is a declaration of the spec: valid.
#version 130
noperspective centroid out vec2 uv;
smooth out float t;
void main() { uv = vec2(0.0); t = 1.0; gl_Position = vec4(0.0); }
