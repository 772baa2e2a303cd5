// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FragColor is a fragment shader output; the vertex language has none of that name.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(1.0);
    gl_Position = vec4(0.0);
}
