#version 330 core
// World-space Blinn-Phong with distance attenuation; the highlight only where N.L > 0.
in vec3 vWorldPos;
in vec3 vWorldNormal;
uniform vec3 uEye;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAlbedo;
uniform float uGloss;
uniform float uFalloff;   // attenuation = 1 / (1 + uFalloff * d^2)
out vec4 outColor;
void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 toLight = uLightPos - vWorldPos;
    float d2 = dot(toLight, toLight);
    vec3 L = normalize(vWorldPos - uLightPos);
    vec3 V = normalize(uEye - vWorldPos);
    vec3 H = normalize(L + V);
    float nl = dot(N, L);
    float atten = 1.0 / (1.0 + uFalloff * d2);
    vec3 ambient = 0.1 * uLightColor;
    vec3 diffuse = max(nl, 0.0) * uLightColor;
    vec3 specular = vec3(0.0);
    if (nl > 0.0) {
        specular = 0.5 * pow(max(dot(N, H), 0.0), uGloss) * uLightColor;
    }
    outColor = vec4((ambient + diffuse + specular) * atten * uAlbedo, 1.0);
}
