#version 110
struct Light { vec3 direction; };
const Light sun = Light(vec3(0.0, 1.0, 0.0));
const vec2 half2 = vec2(0.5) * 2.0, one = vec2(1.0);
float shade(const vec3 n) {
    return max(0.0, dot(n, sun.direction));
}
varying vec3 normal;
void main() {
    gl_FragColor = vec4(shade(normalize(normal)) * half2.x * one.y);
}
