// GLSL 1.10 §7.2 Fragment Shader Special Variables: a shader may assign values to either gl_FragColor or gl_FragData, but not both (no #version: version 110, 3.3).
// Expected: fail.
uniform bool mrt;
void main() {
    if (mrt)
        gl_FragData[1] = vec4(0.0);
    else
        gl_FragColor = vec4(1.0);
}
