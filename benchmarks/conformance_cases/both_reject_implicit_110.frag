#version 110
void main() {
    int i = 1;
    float f = i;
    gl_FragColor = vec4(f);
}
