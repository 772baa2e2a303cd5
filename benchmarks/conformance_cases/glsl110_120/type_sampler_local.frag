// GLSL 1.10 §4.1.7 Samplers: samplers can only be declared as function parameters or uniforms.
// Expected: fail.
#version 110
uniform sampler2D tex;
void main() {
    sampler2D local;
    gl_FragColor = texture2D(tex, vec2(0.5));
}
