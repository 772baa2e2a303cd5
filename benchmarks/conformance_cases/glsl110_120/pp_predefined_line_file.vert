// GLSL 1.10 §3.3 Preprocessor: __LINE__ and __FILE__ substitute decimal integer constants.
// Expected: pass.
#version 110
void main() {
    int line = __LINE__;
    int file = __FILE__;
    gl_Position = vec4(float(line + file));
}
