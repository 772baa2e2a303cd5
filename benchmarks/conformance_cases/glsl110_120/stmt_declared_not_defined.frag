// GLSL 1.10 §6.1 Function Definitions: a function may be declared in this shader and defined in another one linked with it.
// Expected: pass.
#version 110
vec4 shade(vec3 n);
varying vec3 normal;
void main() {
    gl_FragColor = shade(normal);
}
