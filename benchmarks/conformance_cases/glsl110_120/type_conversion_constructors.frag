// GLSL 1.10 §5.4.1 Conversion and Scalar Constructors: int(float) drops the fraction, bool(int), float(bool), ivec2 from floats.
// Expected: pass.
#version 110
void main() {
    int i = int(3.9);
    bool b = bool(2);
    float f = float(b);
    ivec2 v = ivec2(1.5, 2.5);
    gl_FragColor = vec4(float(i), f, float(v.x), float(v.y));
}
