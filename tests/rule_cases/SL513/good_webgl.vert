// No #version and no precision here, but the fragment shader of its program speaks ES, so
// glslang reads both as GLSL ES 1.00, which allows built-in calls in constant initializers.
attribute vec4 position;
void main() {
    const float k = sqrt(2.0);
    gl_Position = position * k;
}
