# Classic Phong vertex stage (shaders/classic_phong.vert), the older slides' interface:
#   layout(location=0) in vec4 vPosition; layout(location=1) in vec3 vNormal;
#   uniform mat4 ModelView, Projection; uniform vec4 LightPosition;   out vec3 fN, fV, fL;
# The reference (model classic_phong_vertex) is the older Phong vertex slide as
# shaders/classic_phong.vert fixes it, in eye space with nothing normalized:
# pos = (ModelView * vPosition).xyz, fN = (ModelView * (vNormal, 0)).xyz, fV = -pos,
# fL = LightPosition.xyz - pos (w != 0) or LightPosition.xyz (w == 0),
# gl_Position = Projection * ModelView * vPosition. Every case checks all four outputs; the
# named cases also state fV by hand.
# The shader transforms normals with ModelView itself, so it only claims correctness for a
# rotation times a UNIFORM scale: the model-views here are rigid plus a uniform scale of 1.5.
name: Classic Phong vertex shader
vertex: ../shaders/classic_phong.vert
model: classic_phong_vertex

uniforms:
  ModelView: "look_at([0.0, 1.0, 6.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]) @ translate([0.4, -0.3, 0.2]) @ rotate(35, [1.0, 1.0, 0.0]) @ scale(1.5)"
  Projection: "perspective(60, 1.0, 0.1, 100.0)"

inputs:
  vPosition: {box: {min: [-1.0, -1.0, -1.0, 1.0], max: [1.0, 1.0, 1.0, 1.0]}}
  # Not unit length: fN is passed on unnormalized.
  vNormal: {vector: {length: [0.5, 2.0]}}
  # A uniform sampled per case: a point light (w = 1) or a directional one (w = 0, xyz toward it).
  LightPosition: {choice: [[5.0, 2.0, 2.0, 1.0], [1.0, 2.0, 3.0, 0.0]]}

samples: 256
seed: 22

cases:
  # ModelView = translate(0, 0, -4) * scale(1.5): pos = (1.5x, 1.5y, 1.5z - 4), fV = -pos.
  - name: point light, translated and scaled vertex
    vPosition: [0.2, -0.4, 0.6, 1.0]
    vNormal: [0.0, 0.0, 2.0]
    ModelView: "translate([0.0, 0.0, -4.0]) @ scale(1.5)"
    LightPosition: [5.0, 2.0, 2.0, 1.0]
    expect: {fV: [-0.3, 0.6, 3.1]}
  - name: directional light (fL = LightPosition.xyz, not xyz - pos)
    vPosition: [0.2, -0.4, 0.6, 1.0]
    vNormal: [0.0, 1.0, 0.0]
    ModelView: "translate([0.0, 0.0, -4.0]) @ scale(1.5)"
    LightPosition: [1.0, 2.0, 3.0, 0.0]
    expect: {fV: [-0.3, 0.6, 3.1]}
  # ModelView = translate(0, 0, -4) * rotate(90 about y) * scale(1.5):
  # (x, y, z) -> (1.5z, 1.5y, -1.5x - 4).
  - name: rotated vertex and normal
    vPosition: [1.0, 0.5, 0.0, 1.0]
    vNormal: [1.0, 0.0, 0.0]
    ModelView: "translate([0.0, 0.0, -4.0]) @ rotate(90, [0.0, 1.0, 0.0]) @ scale(1.5)"
    LightPosition: [0.0, 3.0, 0.0, 1.0]
    expect: {fV: [0.0, -0.75, 5.5]}
  - name: light at the eye (fL = fV)
    vPosition: [-0.4, 0.2, 0.8, 1.0]
    vNormal: [0.0, 0.6, 0.8]
    ModelView: "translate([0.0, 0.0, -4.0]) @ rotate(90, [0.0, 1.0, 0.0]) @ scale(1.5)"
    LightPosition: [0.0, 0.0, 0.0, 1.0]
    expect: {fV: [-1.2, -0.3, 3.4]}
