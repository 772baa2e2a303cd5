// GLSL 1.10 §6.3 Iteration: for with an empty init, condition and expression, while with a declared condition, do-while; break and continue inside them.
// Expected: pass.
#version 110
uniform float limit;
void main() {
    float s = 0.0;
    for (;;) {
        s += 0.1;
        if (s > limit)
            break;
    }
    float t = 0.0;
    while (t < 1.0) {
        t += 0.5;
        if (t > limit)
            continue;
    }
    do {
        s -= 0.1;
    } while (s > 1.0);
    gl_FragColor = vec4(s, t, 0.0, 1.0);
}
