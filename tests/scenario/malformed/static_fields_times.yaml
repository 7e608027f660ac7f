# expect: 16:11 output.fields
hfdea: 1
name: m
geometry:
  inner_radius: 142 um
  outer_radius: 235 um
  length: 20 mm
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load:
  hanging_mass: 0.6 g
study: static
model: axisymmetric
output:
  fields: [3 s, 5 s]   # review F11: times in a static study were ignored
