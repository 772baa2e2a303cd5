// GLSL 1.10 §3.3 Preprocessor: #extension all : disable (or warn) is allowed.
// Expected: pass.
#version 110
#extension all : disable
void main() {
    gl_FragColor = vec4(1.0);
}
