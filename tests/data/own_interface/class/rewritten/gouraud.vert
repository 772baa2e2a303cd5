#version 410
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
struct Lamp { vec4 ambient; vec4 diffuse; vec4 specular; vec3 position; };
struct Surface { vec4 ambient; vec4 diffuse; vec4 specular; vec4 emission; float shininess; };
uniform mat4 uModelView, uProjection, uNormalMatrix;
uniform vec4 uSceneAmbient;
uniform Lamp uLamp;
uniform Surface uSurface;
out vec4 vColor;

vec3 unit(vec3 v) { return v * inversesqrt(dot(v, v)); }
float unusedHelper(float x) { return x * x + 1.0; }

void main() {
    vec3 eyePos = (uModelView * vec4(inPosition, 1.0)).xyz;
    vec3 n = unit(mat3(uNormalMatrix) * inNormal);
    vec3 l = unit(uLamp.position - eyePos);
    vec3 h = unit(l + unit(-eyePos));
    float lambert = max(0.0, dot(l, n));
    float spec = step(0.0, dot(n, l)) * pow(clamp(dot(h, n), 0.0, 1.0), uSurface.shininess);
    if (dot(n, l) == 0.0) spec = 0.0;
    vec4 c = uSurface.emission + (uSceneAmbient + uLamp.ambient) * uSurface.ambient
           + lambert * uLamp.diffuse * uSurface.diffuse
           + spec * uLamp.specular * uSurface.specular;
    vColor = vec4(c.rgb, 1.0);
    gl_Position = uProjection * vec4(eyePos, 1.0);
}
