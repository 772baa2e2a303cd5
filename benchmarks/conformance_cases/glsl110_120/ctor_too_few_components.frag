// GLSL 1.10 §5.4.2 Vector and Matrix Constructors: there must be enough components to initialize every component.
// Expected: fail.
#version 110
void main() {
    vec4 v = vec4(1.0, 2.0);
    gl_FragColor = v;
}
