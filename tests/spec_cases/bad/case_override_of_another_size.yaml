# expect-error: {path}:14: material.diffuse: cases give values of different sizes ([3] and [4]) (hint: give every case the same size)
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light: {position: [5, 2, 2]}
  material: gold
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: [0.0, 0.0, 1.0]
  varyingVertPos: {in_front_of_camera: {distance: [2.0, 8.0]}}
samples: 4
cases:
  - name: dull
    material.diffuse: [0.5, 0.5, 0.5]
