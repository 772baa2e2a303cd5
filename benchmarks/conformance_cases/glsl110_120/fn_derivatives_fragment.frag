// GLSL 1.10 §8.8 Fragment Processing Functions: dFdx, dFdy and fwidth in a fragment shader.
// Expected: pass.
#version 110
varying vec2 uv;
void main() {
    gl_FragColor = vec4(dFdx(uv), dFdy(uv.x), fwidth(uv.y));
}
