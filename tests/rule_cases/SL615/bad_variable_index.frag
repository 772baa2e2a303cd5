#version 150
uniform int which;
uniform Transform {
    mat4 m;
} transforms[4];
out vec4 color;
void main() {
    color = vec4(0.0);
    for (int i = 0; i < 4; i++)
        color += transforms[i].m[0]; // expect: SL615
    color += transforms[which].m[1]; // expect: SL615
}
