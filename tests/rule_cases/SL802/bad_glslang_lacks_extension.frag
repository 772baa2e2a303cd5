#version 330 core
// glslang 13.1.1 lacks the extension, the driver has it: glslang's error is its own limit,
// a warning with --driver.
#extension GL_ARB_arrays_of_arrays : require // expect: GL001, SL802
out vec4 c;
void main() {
    float a[2][2];
    a[0][0] = 1.0;
    c = vec4(a[0][0]);
}
