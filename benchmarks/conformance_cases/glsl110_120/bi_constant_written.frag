// GLSL 1.10 §7.4 Built-In Constants: the built-in constants are const; writing one is an error (4.3.2).
// Expected: fail.
#version 110
void main() {
    gl_MaxLights = 2;
    gl_FragColor = vec4(1.0);
}
