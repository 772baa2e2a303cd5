// GLSL 1.10 §4.2 Scoping: the if statement's expression does not allow new variables to be declared.
// Expected: fail.
#version 110
uniform float f;
void main() {
    if (bool b = f > 0.0)
        gl_FragColor = vec4(1.0);
}
