// GLSL 1.10 §3.7 Identifiers: identifiers starting with gl_ are reserved and may not be declared as a variable.
// Expected: fail.
#version 110
void main() {
    float gl_brightness = 1.0;
    gl_FragColor = vec4(gl_brightness);
}
