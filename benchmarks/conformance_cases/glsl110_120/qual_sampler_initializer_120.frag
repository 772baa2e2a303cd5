// GLSL 1.20 §4.3.5 Uniform: sampler types cannot have initializers.
// Expected: fail.
#version 120
uniform sampler2D tex = 0;
void main() {
    gl_FragColor = texture2D(tex, vec2(0.5));
}
