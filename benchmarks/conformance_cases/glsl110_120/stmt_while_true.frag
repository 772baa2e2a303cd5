// GLSL 1.10 §6.3 Iteration: while (true) with a break compiles; unreachable code after return does too.
// Expected: pass.
#version 110
uniform float limit;
void main() {
    float x = 0.0;
    while (true) {
        x += 0.5;
        if (x > limit)
            break;
    }
    gl_FragColor = vec4(x);
    return;
    gl_FragColor = vec4(0.0);
}
