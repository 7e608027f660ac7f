# expect: 11:17 material.viscoelastic
hfdea: 1
name: m
geometry:
  inner_radius: 142 um
  outer_radius: 235 um
  length: 20 mm
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
  viscoelastic: [{shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}, {shear_modulus: 1 kPa, relaxation_time: 1 s}]
load:
  hanging_mass: 0.6 g
