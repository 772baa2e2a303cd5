#version 330 core
#extension GL_ARB_arrays_of_arrays : enable
out vec4 c;
void main() {
    float a[2][2];
    a[0][0] = 1.0;
    c = vec4(a[0][0]);
}
