// GLSL 1.10 §7.4 Built-In Constants: gl_MaxLights, gl_MaxTextureCoords and the others are const ints, usable as array sizes.
// Expected: pass.
#version 110
uniform vec4 light[gl_MaxLights];
void main() {
    gl_FragColor = light[gl_MaxLights - 1] * float(gl_MaxTextureUnits + gl_MaxClipPlanes);
}
