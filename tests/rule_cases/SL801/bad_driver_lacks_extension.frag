#version 450
// The driver lacks the extension: its rejection is its own limit (a warning).
#extension GL_EXT_debug_printf : require // expect: SL801
out vec4 c;
void main() {
    c = vec4(1.0);
}
