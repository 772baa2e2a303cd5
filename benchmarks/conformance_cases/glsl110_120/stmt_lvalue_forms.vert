// GLSL 1.10 §5.8 Assignments: components, swizzles without repeats, matrix columns and elements are l-values; ++ applies to them.
// Expected: pass.
#version 110
void main() {
    vec4 v = vec4(0.0);
    mat4 m = mat4(1.0);
    v.x++;
    v.zw = vec2(1.0);
    m[0][0] = 2.0;
    m[1] = v;
    gl_Position = m * v;
}
