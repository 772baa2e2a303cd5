// GLSL 1.10 §3.4 Comments: comments do not nest; /* inside a comment has no meaning, the first */ ends it.
// Expected: pass.
#version 110
/* outer /* inner */
void main() {
    gl_FragColor = vec4(1.0);
}
