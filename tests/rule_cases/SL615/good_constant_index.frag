#version 150
const int which = 2;
uniform int pick;
uniform Transform {
    mat4 m[4];
} transforms[4];
in Vertex {
    vec4 tint;
} vin;
out vec4 color;
void main() {
    color = transforms[which].m[pick][0] + transforms[1 + 1].m[0][0] + vin.tint;
}
