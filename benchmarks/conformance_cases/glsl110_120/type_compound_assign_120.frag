// GLSL 1.20 §5.8 Assignments: lvalue op= expression meets the rules of op and of =, so an int converts to the float l-value.
// Expected: pass.
#version 120
void main() {
    float f = 0.5;
    f += 1;
    f *= 2;
    gl_FragColor = vec4(f);
}
