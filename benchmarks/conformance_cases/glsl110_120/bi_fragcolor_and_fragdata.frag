// GLSL 1.10 §7.2 Fragment Shader Special Variables: a shader may assign values to either gl_FragColor or gl_FragData, but not both.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(1.0);
    gl_FragData[0] = vec4(0.0);
}
