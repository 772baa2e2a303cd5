// GLSL 1.10 §5.9 Expressions: the second and third expressions of ?: must be the same type.
// Expected: fail.
#version 110
uniform bool flag;
void main() {
    vec4 c = flag ? vec4(1.0) : vec3(0.0);
    gl_FragColor = c;
}
