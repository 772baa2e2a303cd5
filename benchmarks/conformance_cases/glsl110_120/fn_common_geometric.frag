// GLSL 1.10 §8.1-8.4, 8.6, 8.9: trigonometry, exponentials, common, geometric, vector relational and noise functions with their genType overloads.
// Expected: pass.
#version 110
varying vec3 n;
void main() {
    vec3 l = normalize(n);
    float a = atan(l.y, l.x) + asin(0.5) + radians(90.0);
    vec3 r = reflect(-l, vec3(0.0, 0.0, 1.0)) + refract(l, vec3(0.0, 1.0, 0.0), 0.9);
    float s = smoothstep(0.0, 1.0, a) + step(0.5, a) + mod(a, 2.0) + sign(-a) + inversesqrt(4.0);
    vec3 c = clamp(mix(r, l, 0.5), 0.0, 1.0) + cross(l, r) + faceforward(l, r, l);
    bvec3 lt = lessThan(c, vec3(0.5));
    float m = matrixCompMult(mat2(1.0), mat2(2.0))[0][0] + noise1(a);
    gl_FragColor = vec4(c, s + m + pow(2.0, 3.0) + exp2(1.0) + log2(2.0) + float(any(lt)) + float(all(not(lt))));
}
