#version 440 core
// Two floats packed into one location: same basic type, same interpolation.
layout(location = 1, component = 0) in vec2 uv;
layout(location = 1, component = 2) in vec2 uv2;
out vec4 c;
void main() {
    c = vec4(uv, uv2);
}
