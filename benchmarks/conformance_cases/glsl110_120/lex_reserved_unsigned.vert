// GLSL 1.10 §3.6 Keywords: unsigned is reserved for future use; using it results in an error.
// Expected: fail.
void main() {
    unsigned int n = 1;
    gl_Position = vec4(float(n));
}
