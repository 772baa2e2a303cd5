# expect-error: {path}:8: varyingLightDir: true/false where a number is expected (hint: write a number such as 1.0 or 0.0; only a bool uniform takes true or false)
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light: {position: [5, 2, 2]}
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: true
  varyingVertPos: [0.0, 0.0, -4.0]
