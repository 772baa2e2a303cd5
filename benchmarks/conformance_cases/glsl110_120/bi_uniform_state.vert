// GLSL 1.10 §7.5 Built-In Uniform State: the matrices, gl_LightSource, gl_FrontMaterial, gl_Fog and gl_DepthRange.
// Expected: pass.
#version 110
varying vec4 c;
void main() {
    vec3 n = gl_NormalMatrix * gl_Normal;
    c = gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse * max(dot(n, gl_LightSource[0].position.xyz), 0.0);
    c += gl_Fog.color * gl_DepthRange.near + gl_TextureMatrix[0][0];
    gl_Position = gl_ProjectionMatrix * gl_ModelViewMatrix * gl_Vertex;
}
