// GLSL 1.10 §4.1.8 Structures, 4.3 Type Qualifiers: several declarators in one declaration, a struct declared with a variable, a uniform struct.
// Expected: pass.
#version 110
struct Light {
    vec3 color;
} key;
uniform struct Fog {
    float density;
} fog;
void main() {
    float a, b = 1.0, c;
    a = b;
    c = a + fog.density;
    key.color = vec3(c);
    gl_Position = vec4(key.color, b);
}
