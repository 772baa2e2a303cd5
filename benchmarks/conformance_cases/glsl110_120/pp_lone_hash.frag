// GLSL 1.10 §3.3 Preprocessor: the number sign on a line by itself is ignored.
// Expected: pass.
#version 110
#
void main() {
    gl_FragColor = vec4(1.0);
}
