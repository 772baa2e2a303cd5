// GLSL 1.10 §4.3.6 Varying: a fragment shader can not write to a varying variable.
// Expected: fail.
#version 110
varying vec4 color;
void main() {
    color = vec4(1.0);
    gl_FragColor = color;
}
