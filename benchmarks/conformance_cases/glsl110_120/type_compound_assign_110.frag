// GLSL 1.10 §5.8 Assignments: += on a float with an int operand mixes types; 1.10 has no implicit conversions.
// Expected: fail.
#version 110
void main() {
    float f = 0.5;
    f += 1;
    gl_FragColor = vec4(f);
}
