// GLSL 1.30 7.2 "Fragment Shader Special Variables": a shader assigning gl_FragColor may not assign gl_FragData: invalid.
#version 130
void main() { gl_FragColor = vec4(1.0); gl_FragData[1] = vec4(0.0); }
