// GLSL 1.30 6.1.1 "Function Calling Conventions": recursion is not allowed, not even statically: invalid.
#version 130
uniform int n;
out vec4 color;
float down(int k) { if (k <= 0) return 0.0; return 1.0 + down(k - 1); }
void main() { color = vec4(down(n)); }
