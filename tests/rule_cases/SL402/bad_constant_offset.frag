#version 330 core
// A constant offset keeps the cosine: dot(R, V) + 0.25 is still negative where dot(R, V) < -0.25.
in vec3 varyingNormal;
in vec3 varyingLightDir;
in vec3 varyingVertPos;
uniform float shininess;
out vec4 color;
void main() {
    vec3 N = normalize(varyingNormal);
    vec3 L = normalize(varyingLightDir);
    vec3 V = normalize(-varyingVertPos);
    float s = pow(dot(reflect(-L, N), V) + 0.25, shininess); // expect: SL402
    color = vec4(vec3(s), 1.0);
}
