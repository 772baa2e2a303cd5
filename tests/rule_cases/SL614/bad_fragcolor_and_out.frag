#version 130
out vec4 color;
void main() {
    color = vec4(0.0);
    gl_FragColor = vec4(1.0); // expect: SL614, SL202
}
