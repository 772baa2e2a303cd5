# expect-error: {path}:7: light.ambient: true/false where a number is expected (hint: write a number such as 1.0 or 0.0; only a bool uniform takes true or false)
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  light:
    position: [5, 2, 2]
    ambient: false
  globalAmbient: [0.2, 0.2, 0.2, 1.0]
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: [0.0, 0.0, 1.0]
  varyingVertPos: [0.0, 0.0, -4.0]
