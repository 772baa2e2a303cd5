// GLSL 1.10 §3.6 Keywords: goto is reserved for future use; using it results in an error.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(1.0);
    goto end;
end:
    return;
}
