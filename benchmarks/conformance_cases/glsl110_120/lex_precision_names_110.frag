// GLSL 1.10 §3.6 Keywords: lowp, mediump, highp and precision are neither keywords nor reserved in 1.10; they are identifiers (3.7).
// Expected: pass.
#version 110
void main() {
    float lowp = 0.25;
    float highp = 0.5;
    gl_FragColor = vec4(lowp, highp, 0.0, 1.0);
}
