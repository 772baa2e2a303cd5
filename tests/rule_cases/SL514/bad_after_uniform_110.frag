#version 110
uniform float k;
#extension GL_ARB_texture_rectangle : enable // expect: SL514
void main() {
    gl_FragColor = vec4(k);
}
