// GLSL 1.10 §4.3.2 Const: const initializers are formed from literals, other consts and operators on them, not function calls (built-in calls arrived in GLSL 1.20; no #version: version 110, 3.3).
// Expected: fail.
void main() {
    const float k = sqrt(2.0);
    gl_FragColor = vec4(k);
}
