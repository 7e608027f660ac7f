# expect: 17:14 sweep.parameter
hfdea: 1
name: m
geometry:
  inner_radius: 142 um
  wall_thickness: 93 um
  length: 20 mm
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load:
  hanging_mass: 0.6 g
protocol: {type: staircase, step: 1 kV, max: 2 kV}
study: sweep
model: analytic
sweep:
  parameter: geometry.inner_radius
  values: [100 um, 200 um]
