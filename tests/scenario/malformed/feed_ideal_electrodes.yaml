# expect: 15:9 electrodes.feed
hfdea: 1
name: m
model: axisymmetric
geometry:
  inner_radius: 142 um
  outer_radius: 235 um
  length: 20 mm
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load:
  hanging_mass: 0.6 g
electrodes:
  feed: both
