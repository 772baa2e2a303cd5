#version 110
struct S { float x; vec2 y; };
uniform bool flag;
uniform S a;
uniform S b;
uniform float c[2];
void main() {
    S s = flag ? a : b;
    if (flag)
        s.x = 1.0;
    gl_FragColor = vec4(s.x, s.y, flag ? c[0] : c[1]);
}
