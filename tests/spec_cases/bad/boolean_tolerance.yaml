# expect-error: {path}:10: tolerance.atol must be a finite number >= 0 (hint: e.g. tolerance: {{atol: 1e-4, rtol: 1e-3}})
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light: {position: [5, 2, 2]}
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: [0.0, 0.0, 1.0]
  varyingVertPos: [0.0, 0.0, -4.0]
tolerance: {atol: true}
