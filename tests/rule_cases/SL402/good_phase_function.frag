#version 330 core
// A Henyey-Greenstein phase: the base 1 + g*g - 2*g*cos(theta) is (1 - g)^2 or more for |g| <= 1,
// never negative, although it holds a dot product: the offset by g*g is not a constant.
in vec3 vViewDir;
uniform vec3 sunDir;
uniform float anisotropy;
out vec4 color;
float phase(float cosTheta, float g) {
    float g2 = g * g;
    return (1.0 - g2) / pow(1.0 + g2 - 2.0 * g * cosTheta, 1.5);
}
void main() {
    float c = dot(normalize(vViewDir), sunDir);
    color = vec4(vec3(phase(c, anisotropy)), 1.0);
}
