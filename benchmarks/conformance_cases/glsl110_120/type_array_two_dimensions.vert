// GLSL 1.20 §4.1.9 Arrays: only one-dimensional arrays may be declared.
// Expected: fail.
#version 120
void main() {
    float grid[2][2];
    grid[0][0] = 1.0;
    gl_Position = vec4(grid[0][0]);
}
