#version 330 core
// The guard covers the specular term only: on the path where NdotL <= 0 the diffuse colour is
// negative and still reaches the output.
in vec3 vNormal;
in vec3 vLightDir;
in vec3 vViewDir;
uniform vec3 kd;
uniform vec3 ks;
uniform float shininess;
out vec4 fragColor;
void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(vLightDir);
    float NdotL = dot(N, L);
    vec3 diffuse = kd * NdotL; // expect: SL403
    vec3 specular = vec3(0.0);
    if (NdotL > 0.0) {
        vec3 R = reflect(-L, N);
        specular = ks * pow(max(dot(R, normalize(vViewDir)), 0.0), shininess);
    }
    fragColor = vec4(diffuse + specular, 1.0);
}
