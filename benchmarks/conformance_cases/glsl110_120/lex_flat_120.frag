// GLSL 1.20 §4.3 Storage Qualifiers: the qualifiers are const, attribute, uniform, varying and centroid varying; flat (interpolation qualifiers) is GLSL 1.30.
// Expected: fail.
#version 120
flat varying vec4 color;
void main() {
    gl_FragColor = color;
}
