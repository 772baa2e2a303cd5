// GLSL 1.50 4.3.8.1 and 4.3.8.2: triangles in, triangle_strip out with max_vertices; gl_in, EmitVertex, EndPrimitive (8.10): valid.
#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 color[];
out vec4 fcolor;
void main() {
    for (int i = 0; i < gl_in.length(); i++) { fcolor = color[i]; gl_Position = gl_in[i].gl_Position; EmitVertex(); }
    EndPrimitive();
}
