// GLSL 1.10 §3.3 Preprocessor: #line line and #line line source-string-number are directives.
// Expected: pass.
#version 110
#line 40
#line 10 2
void main() {
    gl_FragColor = vec4(1.0);
}
