// GLSL 1.20 §4.3.3 Constant Expressions: a built-in function call whose arguments are constant expressions is one (except the texture lookups).
// Expected: pass.
#version 120
const vec3 n = normalize(vec3(1.0, 2.0, 2.0));
const float l = length(vec2(3.0, 4.0));
void main() {
    gl_Position = vec4(n, l);
}
