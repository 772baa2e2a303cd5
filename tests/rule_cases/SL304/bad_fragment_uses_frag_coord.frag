#version 330 core
// No input, but it shades by pixel position: it rasterizes.
out vec4 color;
void main() {
    color = vec4(gl_FragCoord.xy / 512.0, 0.0, 1.0);
}
