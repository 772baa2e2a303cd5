// GLSL 1.30 8.1 and 8.3: hyperbolic functions, trunc, round, roundEven, modf, isnan, isinf, integer abs/min/max/clamp: valid.
#version 130
uniform float x;
uniform int i;
uniform uint u;
out vec4 color;
void main() { float whole; float f = sinh(x) + cosh(x) + tanh(x) + asinh(x) + trunc(x) + round(x) + roundEven(x) + modf(x, whole); bool b = isnan(x) || isinf(x); int k = abs(i) + min(i, 2) + clamp(i, 0, 3); uint m = max(u, 1u); color = vec4(f + whole, b ? 1.0 : 0.0, float(k), float(m)); }
