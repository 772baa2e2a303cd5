// GLSL 1.10 §4.1.7 Samplers: samplers cannot be assigned into (and uniforms are read-only, 4.3.5).
// Expected: fail.
#version 110
uniform sampler2D a;
uniform sampler2D b;
void main() {
    a = b;
    gl_FragColor = texture2D(a, vec2(0.5));
}
