#version 150
in Material {
    smooth in vec4 tint;
    varying vec2 uv; // expect: SL613, GL020
};
out vec4 color;
void main() {
    color = tint * vec4(uv, 0.0, 1.0);
}
