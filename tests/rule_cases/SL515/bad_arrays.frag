#version 110
uniform bool flag;
uniform float a[2];
uniform float b[2];
void main() {
    gl_FragColor = vec4((flag ? a : b)[1]); // expect: SL515
}
