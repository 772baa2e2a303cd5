// GLSL 1.10 §7.1 Vertex Shader Special Variables: gl_Position, gl_PointSize and gl_ClipVertex may be written and read back.
// Expected: pass.
#version 110
void main() {
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
    gl_PointSize = 2.0;
    gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;
    gl_Position.z = gl_Position.z * 0.5 + gl_PointSize * 0.0;
}
