#version 110
// worldIT is the world matrix's inverse transpose (an engine's "IT" suffix): a translation in it
// only reaches .w, so vec4(normal, 1.0) keeps the right .xyz.
attribute vec4 position;
attribute vec3 normal;
uniform mat4 world;
uniform mat4 worldIT;
uniform mat4 viewProj;
varying vec3 worldNormal;
void main() {
    vec3 n = (worldIT * vec4(normal, 1.0)).xyz;
    worldNormal = normalize(n);
    gl_Position = viewProj * world * position;
}
