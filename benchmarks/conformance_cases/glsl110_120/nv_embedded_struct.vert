// GLSL 1.10 §4.1.8 Structures: embedded struct definitions with a declarator are part of GLSL 1.10 (no #version: version 110, 3.3).
// Expected: pass.
struct Material {
    struct Colors {
        vec4 diffuse;
    } colors;
    float shininess;
};
uniform Material material;
void main() {
    gl_FrontColor = material.colors.diffuse * material.shininess;
    gl_Position = ftransform();
}
