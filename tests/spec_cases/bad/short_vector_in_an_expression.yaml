# expect-error: {path}:5: varyingLightDir: sizes do not match in 'light.position - varyingVertPos': light.position is a 2-vector (line 5), varyingVertPos is a 3-vector (line 9) (hint: give light.position the size the shader declares)
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light: {position: [5, 2]}
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: "light.position - varyingVertPos"
  varyingVertPos: {in_front_of_camera: {distance: [2.0, 8.0]}}
