# expect: 9:48 material.hyperelastic.Jm
hfdea: 1
name: m
geometry:
  inner_radius: 142 um
  outer_radius: 235 um
  length: 20 mm
material:
  hyperelastic: {model: gent, mu: 100 kPa, Jm: 0}
  relative_permittivity: 2.8
load:
  hanging_mass: 0.6 g
