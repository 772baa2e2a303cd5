// GLSL 1.10 §4.2 Scoping: a variable declared in a for statement is scoped to the end of the following sub-statement.
// Expected: fail.
#version 110
void main() {
    float s = 0.0;
    for (int i = 0; i < 4; i++) {
        s += 0.25;
    }
    gl_FragColor = vec4(s, float(i), 0.0, 1.0);
}
