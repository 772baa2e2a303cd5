// GLSL 1.20 §5.4.4 Array Constructors: float[2](...) constructs an array; an unsized declaration takes the initializer's size (4.1.9).
// Expected: pass.
#version 120
void main() {
    float w[2] = float[2](0.25, 0.75);
    float v[] = float[](1.0, 2.0, 3.0);
    gl_Position = vec4(w[0], w[1], v[2], float(v.length()));
}
