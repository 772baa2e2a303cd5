// GLSL 1.20 §5.4.4 Array Constructors: there must be exactly the same number of arguments as the size of the array.
// Expected: fail.
#version 120
void main() {
    float w[3] = float[3](0.25, 0.75);
    gl_Position = vec4(w[0]);
}
