name: World-space vertex stage
vertex: lit.vert
model:
  name: world_vertex
  map:
    vertex: inPosition
    normal: inNormal
    model: uModel
    view: uView
    projection: uProj
  outputs: {frag_pos: vWorldPos, normal: vWorldNormal}
compare: {vWorldNormal: direction}
uniforms:
  uModel: "translate([0.3, -0.2, 0.0]) @ rotate(40, [0.0, 1.0, 0.0]) @ scale([1.5, 0.6, 1.0])"
  uView: "look_at([1.0, 1.5, 4.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0])"
  uProj: "perspective(45, 1.0, 0.1, 100.0)"
inputs:
  inPosition: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 1.0]}}
  inNormal: {unit_vector: 3}
samples: 128
