// GLSL 1.20 §7.6 Varying Variables: the fragment shader reads gl_PointCoord.
// Expected: pass.
#version 120
void main() {
    gl_FragColor = vec4(gl_PointCoord, 0.0, 1.0);
}
