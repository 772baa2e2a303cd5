// GLSL 1.10 §4.3.4 Attribute: float, vecN and matN attributes are allowed.
// Expected: pass.
#version 110
attribute float size;
attribute mat4 transform;
attribute vec3 position;
void main() {
    gl_PointSize = size;
    gl_Position = transform * vec4(position, 1.0);
}
