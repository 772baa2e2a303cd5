// GLSL 1.20 §4.3.6 Varying: centroid qualifies only varying declarations (grammar: CENTROID VARYING).
// Expected: fail.
#version 120
centroid uniform vec4 color;
void main() {
    gl_FragColor = color;
}
