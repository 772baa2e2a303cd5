// GLSL 1.10 §4.3.6 Varying: float, vector and matrix varyings and arrays of them are allowed; the vertex shader may read a varying it wrote.
// Expected: pass.
#version 110
varying vec4 colors[2];
varying mat2 basis;
void main() {
    colors[0] = vec4(1.0);
    colors[1] = colors[0] * 0.5;
    basis = mat2(1.0);
    gl_Position = vec4(0.0);
}
