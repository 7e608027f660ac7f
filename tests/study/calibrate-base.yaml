# Fiber I (analytic long tube, 0 -> 2 kV in 500 V steps) calibrating its
# permittivity against compare/measured-voltage.csv: the base of the
# calibration's bad-input cases in test_inputs.c (each replaces the data).
hfdea: 1
name: calibrate-base
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, step: 500 V, max: 2 kV}
study: calibrate
model: analytic
calibrate:
  parameters: [{key: material.relative_permittivity, min: 1.5, max: 20}]
  data: [{file: compare/measured-voltage.csv}]
