#version 120
const vec3 light = normalize(vec3(0.1, 1.0, 0.1));
varying vec3 normal;
void main() {
    gl_FragColor = vec4(max(0.0, dot(light, normalize(normal))));
}
