// GLSL 1.10 §6.1.1 Function Calling Conventions: in, out, inout and const in parameters.
// Expected: pass.
#version 110
void split(const in vec4 c, out vec3 rgb, inout float a) {
    rgb = c.rgb;
    a *= c.a;
}
void main() {
    vec3 rgb;
    float a = 0.5;
    split(vec4(1.0), rgb, a);
    gl_FragColor = vec4(rgb, a);
}
