# expect-error: {path}:15: varyingLightDir: sizes do not match in 'light.position - varyingVertPos': light.position is a 2-vector (line 15), varyingVertPos is a 3-vector (line 14) (hint: give light.position the size the shader declares)
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light: {position: [5, 2, 2]}
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: "light.position - varyingVertPos"
  varyingVertPos: {in_front_of_camera: {distance: [2.0, 8.0]}}
samples: 4
cases:
  - name: head-on
    varyingNormal: [0.0, 0.0, 1.0]
    varyingVertPos: [0.0, 0.0, -4.0]
    light.position: [1.0, 2.0]
