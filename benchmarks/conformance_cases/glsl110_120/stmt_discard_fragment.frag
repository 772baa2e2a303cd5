// GLSL 1.10 §6.4 Jumps: discard is allowed in a fragment shader, also conditionally.
// Expected: pass.
#version 110
uniform float alpha;
void main() {
    if (alpha < 0.5)
        discard;
    gl_FragColor = vec4(alpha);
}
