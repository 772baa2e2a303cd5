# expect-error: {path}:7: varyingNormal: unit_vector 'dim': true/false where a number is expected (hint: write a number such as 1.0 or 0.0; only a bool uniform takes true or false)
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light: {position: [5, 2, 2]}
inputs:
  varyingNormal: {unit_vector: {dim: true}}
  varyingLightDir: [0.0, 0.0, 1.0]
  varyingVertPos: [0.0, 0.0, -4.0]
