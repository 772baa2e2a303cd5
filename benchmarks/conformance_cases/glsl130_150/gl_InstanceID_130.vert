// GLSL 1.30 7.1 "Vertex Shader Special Variables": 1.30 declares no gl_InstanceID (1.40 adds it): invalid.
#version 130
void main() { gl_Position = vec4(float(gl_InstanceID)); }
