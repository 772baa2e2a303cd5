#version 150
uniform Transform { // expect: SL612
    mat4 m;
} transforms[];
out vec4 color;
void main() {
    color = transforms[0].m[0];
}
