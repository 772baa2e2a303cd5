// GLSL 1.10 §5.4 Constructors: constructors exist for the basic types, structures (and arrays in 1.20); there is none for samplers (4.1.7).
// Expected: fail.
#version 110
uniform sampler2D tex;
void main() {
    gl_FragColor = texture2D(sampler2D(tex), vec2(0.5));
}
