// GLSL 1.20 §4.1.3 Integers: integer constants have no suffix (u arrived with unsigned integers in GLSL 1.30).
// Expected: fail.
#version 120
void main() {
    int n = 3u;
    gl_FragColor = vec4(float(n));
}
