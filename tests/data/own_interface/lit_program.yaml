name: The attenuated program on a sphere
vertex: lit.vert
fragment: lit.frag
model:
  vertex:
    name: world_vertex
    map: {vertex: inPosition, normal: inNormal, model: uModel, view: uView, projection: uProj}
    outputs: {frag_pos: vWorldPos, normal: vWorldNormal}
  fragment:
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
    outputs: {color: outColor}
mesh: {sphere: {u_steps: 16, v_steps: 32}}
size: [96, 96]
probes: 300
uniforms:
  uEye: [0.5, 1.0, 3.5]
  uModel: "rotate(30, [1.0, 1.0, 0.0]) @ scale(1.2)"
  uView: "look_at(uEye, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0])"
  uProj: "perspective(45, 1.0, 0.1, 100.0)"
  uLightPos: [2.0, 2.0, 2.0]
  uLightColor: [1.0, 0.9, 0.8]
  uAlbedo: [0.9, 0.5, 0.3]
  uGloss: 24.0
  uFalloff: 0.05
