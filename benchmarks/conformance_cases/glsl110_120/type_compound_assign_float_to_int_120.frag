// GLSL 1.20 §4.1.10 Implicit Conversions: float does not convert to int, so int += float is an error.
// Expected: fail.
#version 120
void main() {
    int i = 1;
    i += 1.5;
    gl_FragColor = vec4(float(i));
}
