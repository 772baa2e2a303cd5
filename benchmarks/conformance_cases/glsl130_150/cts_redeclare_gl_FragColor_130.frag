// GLSL 1.30 3.7 "Identifiers": a predeclared gl_ name may be redeclared only where the specification says so, and gl_FragColor is not such a name (the case of VK-GL-CTS gl30/declarations.test, redeclare_gl_FragColor): invalid.
#version 130
out vec4 gl_FragColor;
void main() { gl_FragColor = vec4(1.0); }
