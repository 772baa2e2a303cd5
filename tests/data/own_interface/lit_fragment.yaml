name: Attenuated Blinn-Phong fragment stage
fragment: lit.frag
model:
  name: world_lighting
  options: {specular: blinn, specular_gate: true}
  map:
    position: vWorldPos
    normal: vWorldNormal
    eye_position: uEye
    light_position: uLightPos
    light_color: "uLightColor / (1.0 + uFalloff * dot(uLightPos - vWorldPos, uLightPos - vWorldPos))"
    object_color: uAlbedo
    shininess: uGloss
    ambient_strength: 0.1
    specular_strength: 0.5
  outputs: {color: outColor}
uniforms:
  uEye: [0.0, 0.5, 3.0]
  uLightPos: [1.5, 1.0, 2.0]
  uLightColor: [1.0, 0.9, 0.8]
  uAlbedo: [0.9, 0.5, 0.3]
  uGloss: 24.0
  uFalloff: 0.05
inputs:
  vWorldPos: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 1.0]}}
  vWorldNormal: {vector: {length: [0.5, 2.0]}}
samples: 256
seed: 5
cases:
  - name: light and eye above the surface
    vWorldPos: [0.0, 0.0, 0.0]
    vWorldNormal: [0.0, 0.0, 2.0]
    uLightPos: [0.0, 0.0, 3.0]
    uEye: [0.0, 0.0, 5.0]
  - name: light behind the surface, eye in front (ambient only)
    vWorldPos: [0.0, 0.0, 0.0]
    vWorldNormal: [0.0, 0.0, 1.0]
    uLightPos: [0.0, 0.0, -3.0]
    uEye: [0.0, 0.0, 3.0]
  - name: light just below the horizon, eye across from it (N.H > 0, so only the gate stops the highlight)
    vWorldPos: [0.0, 0.0, 0.0]
    vWorldNormal: [0.0, 0.0, 1.0]
    uLightPos: [2.985, 0.0, -0.2985]
    uEye: [-2.7, 0.0, 1.308]
properties:
  examples: 10
  check: [reference, finite, normal_length]
