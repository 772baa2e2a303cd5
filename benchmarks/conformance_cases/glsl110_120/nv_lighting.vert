// GLSL 1.10 §7.5 Built-In Uniform State: a fixed-function style vertex shader of GLSL 1.10 (no #version: version 110, 3.3).
// Expected: pass.
varying vec3 normal;
varying vec3 toLight;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    toLight = gl_LightSource[0].position.xyz - eye.xyz;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
