// GLSL 1.40 4.3.5.1 "Uniform Blocks": a uniform block; repeating uniform on a member is optional: valid.
#version 140
uniform Transform {
    mat4 ModelViewMatrix;
    uniform mat3 NormalMatrix;
    float Deformation;
};
out vec4 color;
void main() { color = ModelViewMatrix[0] * Deformation + vec4(NormalMatrix[0], 1.0); }
