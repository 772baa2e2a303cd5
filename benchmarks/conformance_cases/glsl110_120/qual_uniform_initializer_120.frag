// GLSL 1.20 §4.3.5 Uniform: uniforms may have initializers; the value is set at link time.
// Expected: pass.
#version 120
uniform vec4 tint = vec4(1.0, 0.5, 0.25, 1.0);
void main() {
    gl_FragColor = tint;
}
