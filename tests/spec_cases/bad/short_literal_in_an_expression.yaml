# expect-error: {path}:6: light.position: sizes do not match in '[1, 2] + offset': [1, 2] is a 2-vector, offset is a 3-vector (line 5) (hint: give the operands the same size (or one of them a single number))
fragment: ../../../shaders/phong.frag
model: phong
uniforms:
  offset: [0.0, 1.0, 0.0]
  light: {position: "[1, 2] + offset"}
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: [0.0, 0.0, 1.0]
  varyingVertPos: [0.0, 0.0, -4.0]
cases:
  - name: one
