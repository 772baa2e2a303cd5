#version 330 core
// glslang 13.1.1 accepts gl_FragColor beside a declared output; GLSL and the driver do not.
out vec4 c; // expect: SL801
void main() {
    c = vec4(1.0);
    gl_FragColor = vec4(0.0); // expect: SL202
}
