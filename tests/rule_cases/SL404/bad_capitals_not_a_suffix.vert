#version 110
// UNIT is all capitals: no "IT" suffix of a camelCase name, so not taken for an inverse transpose.
attribute vec4 position;
attribute vec3 normal;
uniform mat4 UNIT;
uniform mat4 viewProj;
varying vec3 worldNormal;
void main() {
    vec3 n = (UNIT * vec4(normal, 1.0)).xyz; // expect: SL404
    worldNormal = normalize(n);
    gl_Position = viewProj * position;
}
