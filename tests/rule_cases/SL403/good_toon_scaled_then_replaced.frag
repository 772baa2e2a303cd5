#version 330 core
// Toon bands: the colour is scaled first, then replaced by black on every path where the
// intensity is at or below the lowest band, so no negative light reaches the output.
in vec3 vNormal;
uniform vec3 lightDir;
uniform vec3 baseColor;
out vec4 fragColor;
void main() {
    vec3 N = normalize(vNormal);
    float intensity = dot(N, -lightDir) + 0.1;
    vec3 shaded = intensity * baseColor;
    if (intensity > 0.8) {
    } else if (intensity > 0.3) {
        shaded = 0.6 * shaded;
    } else if (intensity > 0.02) {
        shaded = 0.25 * shaded;
    } else {
        shaded = vec3(0.0);
    }
    fragColor = vec4(shaded, 1.0);
}
