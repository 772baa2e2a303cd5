// GLSL 1.10 §6.3 Iteration: a for loop's init may declare several variables and its body may assign them (no restriction in desktop GLSL).
// Expected: pass.
#version 110
void main() {
    float s = 0.0;
    for (int i = 0, j = 4; i < j; ++i) {
        if (i == 1)
            i = 2;
        s += 0.25;
    }
    gl_FragColor = vec4(s);
}
