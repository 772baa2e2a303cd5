void main() {
    const float x = sin(1.0);
    gl_Position = vec4(x);
}
