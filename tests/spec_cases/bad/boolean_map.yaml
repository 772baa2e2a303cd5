# expect-error: {path}:5: map.material.shininess: true/false where a number is expected (hint: write a number such as 1.0 or 0.0; only a bool uniform takes true or false)
fragment: ../../../shaders/phong.frag
model: phong
options: {}
map: {material.shininess: true}
uniforms:
  light: {position: [5, 2, 2]}
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: [0.0, 0.0, 1.0]
  varyingVertPos: [0.0, 0.0, -4.0]
