// No #version: GLSL 1.10 for the driver and for glslang alike (the file speaks no ES), so the
// driver's rejection of the constant initializer is an error, as with #version 110.
void main() {
    const float x = sin(1.0); // expect: SL801, SL513
    gl_Position = vec4(x);
}
