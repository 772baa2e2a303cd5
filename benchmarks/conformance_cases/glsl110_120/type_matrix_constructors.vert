// GLSL 1.10 §5.4.2 Vector and Matrix Constructors: matrices from one scalar (the diagonal), from columns, and from scalars and vectors mixed.
// Expected: pass.
#version 110
void main() {
    mat2 a = mat2(2.0);
    mat2 b = mat2(vec2(1.0, 0.0), vec2(0.0, 1.0));
    mat2 c = mat2(vec3(1.0), 0.5);
    mat3 d = mat3(vec3(1.0), vec3(0.0), vec3(0.0, 0.0, 1.0));
    gl_Position = vec4((a * b * c)[0], d[2].xy);
}
