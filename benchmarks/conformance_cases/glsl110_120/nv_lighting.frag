// GLSL 1.10 §8.4 Geometric Functions: a diffuse fragment shader of GLSL 1.10, floats without precision qualifiers (no #version: version 110, 3.3).
// Expected: pass.
uniform sampler2D tex;
varying vec3 normal;
varying vec3 toLight;
void main() {
    float d = max(dot(normalize(normal), normalize(toLight)), 0.0);
    vec4 albedo = texture2D(tex, gl_TexCoord[0].st);
    gl_FragColor = vec4(albedo.rgb * d, albedo.a);
}
