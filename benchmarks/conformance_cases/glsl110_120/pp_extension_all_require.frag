// GLSL 1.10 §3.3 Preprocessor: require gives an error on the #extension if all is specified.
// Expected: fail.
#version 110
#extension all : require
void main() {
    gl_FragColor = vec4(1.0);
}
