// GLSL 1.20 §4.1.10 Implicit Conversions: only int to float (and ivecN to vecN) is implicit; float to int is not.
// Expected: fail.
#version 120
void main() {
    int i = 1.5;
    gl_FragColor = vec4(float(i));
}
