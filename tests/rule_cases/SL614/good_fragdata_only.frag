#version 130
void main() {
    gl_FragData[0] = vec4(1.0); // expect: SL202
}
