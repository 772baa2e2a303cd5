// GLSL 1.10 §4.1.1 Void: void is only for functions that return no value; there is no void variable.
// Expected: fail.
#version 110
void main() {
    void nothing;
    gl_FragColor = vec4(1.0);
}
