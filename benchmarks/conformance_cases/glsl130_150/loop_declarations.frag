// GLSL 1.30 6.3 "Iteration": a for init-statement and a while condition may declare a variable: valid.
#version 130
uniform int n;
out vec4 color;
void main() { float v = 0.0; for (int i = 0; i < n; ++i) v += 1.0; int k = n; while (bool go = k > 0) { k--; v += 0.5; } color = vec4(v); }
