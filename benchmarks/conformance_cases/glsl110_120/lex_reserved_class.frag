// GLSL 1.10 §3.6 Keywords: class is reserved for future use; using it results in an error.
// Expected: fail.
#version 110
void main() {
    float class = 1.0;
    gl_FragColor = vec4(class);
}
