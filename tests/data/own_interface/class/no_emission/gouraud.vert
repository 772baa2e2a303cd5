#version 330 core
// Vertex-lit Blinn-Phong (Gouraud), lighting in eye space, specular gated on N.L.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

struct Lamp { vec4 ambient; vec4 diffuse; vec4 specular; vec3 position; };
struct Surface { vec4 ambient; vec4 diffuse; vec4 specular; vec4 emission; float shininess; };

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat4 uNormalMatrix;
uniform vec4 uSceneAmbient;
uniform Lamp uLamp;
uniform Surface uSurface;

out vec4 vColor;

void main() {
    vec4 p = uModelView * vec4(inPosition, 1.0);
    vec3 N = normalize((uNormalMatrix * vec4(inNormal, 0.0)).xyz);
    vec3 L = normalize(uLamp.position - p.xyz);
    vec3 V = normalize(-p.xyz);
    vec3 H = normalize(L + V);
    float nl = dot(N, L);
    vec3 ambient = (uSceneAmbient * uSurface.ambient + uLamp.ambient * uSurface.ambient).xyz;
    vec3 diffuse = uLamp.diffuse.xyz * uSurface.diffuse.xyz * max(nl, 0.0);
    vec3 specular = vec3(0.0);
    if (nl > 0.0) {
        specular = uLamp.specular.xyz * uSurface.specular.xyz * pow(max(dot(N, H), 0.0), uSurface.shininess);
    }
    vColor = vec4(ambient + diffuse + specular, 1.0);
    gl_Position = uProjection * p;
}
