// GLSL 1.10 §7.6 Varying Variables: gl_FrontColor is a vertex shader varying; the fragment shader reads gl_Color.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = gl_FrontColor;
}
