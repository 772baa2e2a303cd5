// GLSL 1.30 3.7 "Identifiers": gl_FragData may not be redeclared (the case of VK-GL-CTS gl30/declarations.test, redeclare_gl_FragData): invalid.
#version 130
out vec4 gl_FragData[];
void main() { gl_FragData[0] = vec4(1.0); }
