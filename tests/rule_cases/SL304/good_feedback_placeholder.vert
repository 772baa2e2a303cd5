#version 300 es
// A transform feedback update: GL ES links it with an empty fragment stage.
in highp vec3 iPosition;
in highp vec3 iVelocity;
out highp vec3 position;
out highp vec3 velocity;
uniform highp float dt;
void main() {
    velocity = iVelocity;
    position = iPosition + iVelocity * dt;
}
