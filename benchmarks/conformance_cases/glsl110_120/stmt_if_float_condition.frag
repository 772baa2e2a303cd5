// GLSL 1.10 §6.2 Selection: the conditional expression of if must be a Boolean.
// Expected: fail.
#version 110
uniform float f;
void main() {
    if (f)
        gl_FragColor = vec4(1.0);
}
