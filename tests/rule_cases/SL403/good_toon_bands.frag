#version 330 core
// Toon shading: the dot product only picks a band.
in vec3 varyingNormal;
in vec3 varyingLightDir;
uniform vec3 kd;
out vec4 color;
void main() {
    float intensity = dot(normalize(varyingNormal), normalize(varyingLightDir));
    vec3 tone = kd * 0.2;
    if (intensity > 0.95) {
        tone = kd;
    } else if (intensity > 0.5) {
        tone = kd * 0.6;
    }
    color = vec4(tone, 1.0);
}
