# expect-error: {path}:8: varyingLightDir: model quantity 'light_dir' takes shape [3], the value has [2]
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light: {position: [5, 2, 2]}
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: [1.0, 2.0]
  varyingVertPos: [0.0, 0.0, -4.0]
cases:
  - name: one
