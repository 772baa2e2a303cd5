// GLSL 1.10 §4.3.2 Const: it is an error to write to a const variable outside its declaration, so it must be initialized when declared.
// Expected: fail.
#version 110
void main() {
    const float k;
    gl_FragColor = vec4(k);
}
