#version 130
out vec4 c;
void main() {
    c = vec4(1.0);
    gl_FragData[0] = vec4(0.0);
}
