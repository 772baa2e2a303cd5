// GLSL 1.30 3.3 #extension require with GL_ARB_draw_instanced, which declares gl_InstanceIDARB: valid.
#version 130
#extension GL_ARB_draw_instanced : require
void main() { gl_Position = vec4(float(gl_InstanceIDARB)); }
