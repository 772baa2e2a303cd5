#version 400 core
layout(triangles, invocations = 2) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 color[3];
in vec2 uv[];
out vec4 fcolor;
void main() {
    for (int i = 0; i < 3; i++) {
        fcolor = color[i] + vec4(uv[i], 0.0, float(gl_InvocationID));
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
}
