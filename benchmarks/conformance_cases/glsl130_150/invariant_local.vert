// GLSL 1.30 4.6.1 "The Invariant Qualifier": all uses of invariant must be at global scope: invalid.
#version 130
void main() { invariant float x = 1.0; gl_Position = vec4(x); }
