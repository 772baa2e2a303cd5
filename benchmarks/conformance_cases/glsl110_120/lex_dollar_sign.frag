// GLSL 1.10 §3.1 Character Set: $ is not in the source character set; it is no token of the language.
// Expected: fail.
#version 110
void main() {
    float $x = 1.0;
    gl_FragColor = vec4(1.0);
}
