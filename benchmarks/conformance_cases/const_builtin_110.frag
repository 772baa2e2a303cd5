#version 110
void main() {
    const float x = sin(1.0);
    gl_FragColor = vec4(x);
}
