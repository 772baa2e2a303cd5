// GLSL 1.10 §5.4 Constructors: components are consumed left to right; the last argument may be only partly used; bool and int arguments are converted.
// Expected: pass.
#version 110
void main() {
    vec3 a = vec3(vec2(0.1, 0.2), 0.3);
    vec4 b = vec4(a.x, vec4(1.0).xyz);
    vec3 c = vec3(vec4(0.5));
    vec2 d = vec2(true, 2);
    gl_FragColor = b + vec4(c, d.x) + vec4(a, d.y);
}
