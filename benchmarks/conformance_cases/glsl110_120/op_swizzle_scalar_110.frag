// GLSL 1.10 §5.5 Vector Components: component selection applies to vectors; a float has no .x in 1.10.
// Expected: fail.
#version 110
void main() {
    float f = 1.0;
    gl_FragColor = vec4(f.x);
}
