#version 110
// GLSL 1.10 has no built-in calls in constant expressions (1.20 added them): glslang 13.1.1
// accepts this, the driver rightly rejects it, and its rejection is trusted (an error); SL513
// finds it without the driver.
void main() {
    const float x = sin(1.0); // expect: SL801, SL513
    gl_FragColor = vec4(x);
}
