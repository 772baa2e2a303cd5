// GLSL 1.20 §4.3.6 Varying: centroid varying declares a varying sampled within the primitive.
// Expected: pass.
#version 120
centroid varying vec2 uv;
invariant centroid varying vec4 color;
void main() {
    gl_FragColor = color * uv.x;
}
