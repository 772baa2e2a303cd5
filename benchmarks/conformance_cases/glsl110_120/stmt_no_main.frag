// GLSL 1.10 §6.1 Function Definitions: a shader need not contain a function named main (one shader of the linked set must).
// Expected: pass.
#version 110
uniform vec4 tint;
vec4 shade(vec4 c) {
    return c * tint;
}
