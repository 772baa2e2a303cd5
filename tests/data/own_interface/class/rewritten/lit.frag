#version 450 core
in vec3 vWorldPos;
in vec3 vWorldNormal;
uniform vec3 uEye, uLightPos, uLightColor, uAlbedo;
uniform float uGloss;
uniform float uFalloff;
layout(location = 0) out vec4 outColor;
const float AMBIENT = 0.1;
const float SPECULAR = 0.5;
void main() {
    vec3 normal = vWorldNormal / length(vWorldNormal);
    vec3 d = uLightPos - vWorldPos;
    float dist = length(d);
    vec3 toLight = d / dist;
    vec3 toEye = normalize(uEye - vWorldPos);
    vec3 halfway = normalize(toLight + toEye);
    float diff = dot(normal, toLight);
    float s = diff > 0.0 ? SPECULAR * pow(max(dot(halfway, normal), 0.0), uGloss) : 0.0;
    vec3 lit = uLightColor * (AMBIENT + max(diff, 0.0) + s);
    outColor = vec4(uAlbedo * lit / (1.0 + uFalloff * dist * dist), 1.0);
}
