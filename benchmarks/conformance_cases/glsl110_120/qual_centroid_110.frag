// GLSL 1.10 §3.6 Keywords: centroid is no keyword of GLSL 1.10 (GLSL 1.20's 4.3.6), so this declaration is a syntax error.
// Expected: fail.
#version 110
centroid varying vec2 uv;
void main() {
    gl_FragColor = vec4(uv, 0.0, 1.0);
}
