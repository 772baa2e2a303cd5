// GLSL 1.10 §5.4.2 Vector and Matrix Constructors: a vector constructor needs arguments for every component; vec4() has none.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4();
}
