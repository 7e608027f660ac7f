# expect: 19:21 sweep.pullin_tolerance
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
study: sweep
model: long-fiber
sweep:
  parameter: geometry.length
  values: [20 mm]
  inner_study: transient
  pullin_tolerance: 1e-6   # review F11: a transient sweep does not locate the pull-in
