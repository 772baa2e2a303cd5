// GLSL 1.10 §4.1.8 Structures: the struct name shares the name space of variables, with the same scoping rules; a variable of that name in the same scope redeclares it (4.2).
// Expected: fail.
#version 110
struct Light {
    float power;
};
float Light;
void main() {
    gl_FragColor = vec4(1.0);
}
