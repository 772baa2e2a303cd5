name: Vertex-lit Blinn-Phong (gated)
vertex: gouraud.vert
model:
  name: gouraud
  options: {specular: blinn, specular_gate: true}
  map:
    vertex: inPosition
    normal: inNormal
    mv_matrix: uModelView
    proj_matrix: uProjection
    norm_matrix: uNormalMatrix
    global_ambient: uSceneAmbient
    light.ambient: uLamp.ambient
    light.diffuse: uLamp.diffuse
    light.specular: uLamp.specular
    light.position: uLamp.position
    material.ambient: uSurface.ambient
    material.diffuse: uSurface.diffuse
    material.specular: uSurface.specular
    material.emission: uSurface.emission
    material.shininess: uSurface.shininess
  outputs: {color: vColor}
uniforms:
  uModelView: "look_at([0.0, 1.0, 6.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]) @ rotate(35, [1.0, 1.0, 0.0]) @ scale([1.6, 0.7, 1.0])"
  uProjection: "perspective(60, 1.0, 0.1, 100.0)"
  uNormalMatrix: "inverse_transpose(uModelView)"
  uSceneAmbient: [0.2, 0.2, 0.2, 1.0]
  uLamp:
    ambient: [0.1, 0.05, 0.05, 1.0]
    diffuse: [0.9, 0.8, 0.6, 1.0]
    specular: [0.5, 0.7, 1.0, 1.0]
    position: [4.0, 3.0, 1.0]
  uSurface:
    ambient: [0.3, 0.2, 0.1, 1.0]
    diffuse: [0.7, 0.5, 0.3, 1.0]
    specular: [0.6, 0.6, 0.6, 1.0]
    emission: [0.05, 0.1, 0.0, 1.0]
    shininess: 20.0
inputs:
  inPosition: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 1.0]}}
  inNormal: {unit_vector: 3}
samples: 200
seed: 11
cases:
  - name: vertex at the origin facing the camera
    inPosition: [0.0, 0.0, 0.0]
    inNormal: [0.0, 0.0, 1.0]
  - name: light behind the surface (no highlight allowed)
    inPosition: [0.0, 0.0, 0.0]
    inNormal: [0.0, 0.0, 1.0]
    uLamp.position: [0.0, 0.5, -20.0]
properties:
  examples: 10
  check: [reference, finite, light_behind]
