// GLSL 1.20 §3.6 Keywords: lowp, mediump, highp and precision are reserved for future use; using them results in an error.
// Expected: fail.
#version 120
precision mediump float;
void main() {
    gl_FragColor = vec4(1.0);
}
