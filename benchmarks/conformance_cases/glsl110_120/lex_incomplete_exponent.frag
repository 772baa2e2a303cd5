// GLSL 1.10 §4.1.4 Floats: an exponent part is e or E followed by an optional sign and a digit sequence; 1.0e has none.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(1.0e);
}
