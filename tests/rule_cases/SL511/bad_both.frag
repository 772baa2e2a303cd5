#version 110
// GLSL 1.10 section 7.2: gl_FragColor or gl_FragData, not both; static, so an untaken branch counts.
uniform bool mrt;
void store(vec4 c) {
    gl_FragColor = c;
}
void main() { // expect: SL305
    if (mrt)
        gl_FragData[1] = vec4(0.0); // expect: SL511
    else
        store(vec4(1.0));
}
