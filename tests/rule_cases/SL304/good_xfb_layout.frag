#version 440 core
out vec4 color;
void main() {
    color = vec4(gl_FragCoord.xy / 512.0, 0.0, 1.0);
}
