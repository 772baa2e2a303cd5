// GLSL 1.40 7.2 "Fragment Shader Special Variables": gl_FragColor is deprecated, still declared: valid.
#version 140
void main() { gl_FragColor = vec4(1.0); }
