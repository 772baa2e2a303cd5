#version 420
in vec3 inPosition;
in vec3 inNormal;
uniform mat4 uModel, uView, uProj;
out vec3 vWorldPos;
out vec3 vWorldNormal;
void main() {
    mat3 nm = transpose(inverse(mat3(uModel)));
    vWorldNormal = normalize(nm * inNormal);
    vWorldPos = vec3(uModel * vec4(inPosition, 1.0));
    gl_Position = uProj * (uView * vec4(vWorldPos, 1.0));
}
