// No #version (GLSL 1.10): gl_FragData alone, and gl_FragColor only read back.
void main() {
    gl_FragData[0] = vec4(1.0);
    gl_FragData[1] = gl_FragData[0] * 0.5;
}
