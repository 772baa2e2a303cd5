// GLSL 1.10 §5.8 Assignments: ivec2 does not convert to vec2 without a constructor.
// Expected: fail.
#version 110
void main() {
    vec2 v = ivec2(1, 2);
    gl_FragColor = vec4(v, 0.0, 1.0);
}
