// GLSL 1.10 §5.4.1 Conversion and Scalar Constructors: a scalar constructor with a non-scalar parameter takes its first element.
// Expected: pass.
#version 110
void main() {
    float f = float(vec3(0.5, 1.0, 2.0));
    int i = int(bvec2(true, false));
    gl_FragColor = vec4(f, float(i), 0.0, 1.0);
}
