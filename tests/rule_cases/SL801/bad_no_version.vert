// No #version: the driver reads GLSL 1.10 and rejects the constant initializer, but a host
// that prepends "#version 330" would not, so the rejection is a warning.
void main() {
    const float x = sin(1.0); // expect: SL801
    gl_Position = vec4(x);
}
