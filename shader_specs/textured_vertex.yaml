# Lit and textured vertex stage (shaders/textured.vert): the #version 430 Phong vertex interface
# plus   layout(location=2) in vec2 texCoord;  out vec2 tc;
# The reference is the lecture's Phong vertex slide with the texture coordinate passed on
# unchanged (model textured_phong_vertex = phong_vertex + tc = texCoord; normal_w 0.0 as in
# phong_vertex.yaml): every case, sampled ones included, checks varyingVertPos,
# varyingLightDir, varyingNormal, gl_Position and tc. The named cases also state tc by hand.
name: Textured vertex shader
vertex: ../shaders/textured.vert
model: textured_phong_vertex
options:
  normal_w: 0.0

uniforms:
  # Rotation, translation and a NON-UNIFORM scale (see phong_vertex.yaml).
  mv_matrix: "look_at([0.0, 1.0, 6.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]) @ translate([0.4, -0.3, 0.2]) @ rotate(35, [1.0, 1.0, 0.0]) @ scale([1.6, 0.7, 1.0])"
  proj_matrix: "perspective(60, 1.0, 0.1, 100.0)"
  norm_matrix: "inverse_transpose(mv_matrix)"
  light:
    position: [5.0, 2.0, 2.0]   # eye space

inputs:
  vertPos: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 1.0]}}
  vertNormal: {vector: {length: [0.5, 2.0]}}
  # Outside [0, 1] too: the vertex stage passes them on; wrapping is the sampler's job.
  texCoord: {box: {min: [-1.5, -1.5], max: [2.5, 2.5]}}

samples: 256
seed: 13

cases:
  - name: texture origin
    vertPos: [0.0, 0.0, 0.0]
    vertNormal: [0.0, 0.0, 1.0]
    texCoord: [0.0, 0.0]
    expect: {tc: [0.0, 0.0]}
  - name: s and t differ (a swapped pair is caught)
    vertPos: [0.5, 0.2, -0.3]
    vertNormal: [1.0, 0.0, 0.0]
    texCoord: [0.25, 0.75]
    expect: {tc: [0.25, 0.75]}
  - name: coordinates outside [0, 1] are passed on unwrapped
    vertPos: [-0.7, 0.9, 0.4]
    vertNormal: [0.0, 2.0, 0.0]
    texCoord: [1.375, -0.625]
    expect: {tc: [1.375, -0.625]}
  - name: norm_matrix with a translation column (rigid mv_matrix passed as its own normal matrix)
    vertPos: [0.3, -0.6, 0.5]
    vertNormal: [0.0, 0.0, 1.0]
    texCoord: [0.9, 0.1]
    mv_matrix: "look_at([0.0, 1.0, 6.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]) @ rotate(35, [1.0, 1.0, 0.0])"
    norm_matrix: "mv_matrix"
    expect: {tc: [0.9, 0.1]}
