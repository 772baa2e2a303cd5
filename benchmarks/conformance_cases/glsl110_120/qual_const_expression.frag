// GLSL 1.10 §4.3.2 Const: a const initializer may combine literals, other consts and constructors.
// Expected: pass.
#version 110
const float a = 0.5;
const vec3 b = vec3(a, a * 2.0, 1.0 - a);
const vec4 c = vec4(b.zyx, a);
void main() {
    gl_FragColor = c;
}
