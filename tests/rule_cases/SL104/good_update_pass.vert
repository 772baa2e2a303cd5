#version 410 core
// Pass 1 updates the particles into transform feedback buffers (GL_RASTERIZER_DISCARD), pass 2
// renders them: the update's outputs are captured, not read by the fragment stage.
uniform int Pass;
uniform float dt;
uniform mat4 mvp;
in vec3 VertexPosition;
in vec3 VertexVelocity;
out vec3 Position;
out vec3 Velocity;
out float Transp;
void update() {
    if (VertexPosition.y < 0.0) {
        Position = vec3(0.0);
        Velocity = -VertexVelocity;
        return;
    }
    Position = VertexPosition + VertexVelocity * dt;
    Velocity = VertexVelocity;
}
void render() {
    Transp = clamp(VertexPosition.y, 0.0, 1.0);
    gl_Position = mvp * vec4(VertexPosition, 1.0);
}
void main() {
    if (Pass == 1)
        update();
    else
        render();
}
