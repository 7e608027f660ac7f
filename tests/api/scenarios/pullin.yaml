# Static levels past the pull-in of fiber I's long tube (5211 V): the run
# stops with exit 3 after the 5 kV level.
hfdea: 1
name: api-pullin
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, step: 1 kV, max: 8 kV}
study: static
model: analytic
output: {directory: out/api-pullin, plots: false}
