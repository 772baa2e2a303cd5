#version 410 core
// The render pass writes an output no fragment input receives: that one is not captured.
uniform int Pass;
uniform float dt;
uniform mat4 mvp;
in vec3 VertexPosition;
in vec3 VertexVelocity;
out vec3 Position;
out vec3 Velocity;
out float Transp;
out vec3 Tint; // expect: SL104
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
    Tint = VertexVelocity;
    gl_Position = mvp * vec4(VertexPosition, 1.0);
}
void main() {
    if (Pass == 1)
        update();
    else
        render();
}
