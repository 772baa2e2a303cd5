// GLSL 1.10 §3.3 Preprocessor: after #error the implementation must consider the shader ill-formed.
// Expected: fail.
#version 110
#error this shader is not finished
void main() {
    gl_Position = vec4(0.0);
}
