// GLSL 1.10 §4.3.4 Attribute: attribute can be used only with float, vec2-4 and mat2-4.
// Expected: fail.
#version 110
attribute int index;
void main() {
    gl_Position = vec4(float(index));
}
