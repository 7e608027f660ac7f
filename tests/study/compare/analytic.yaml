# Fiber I, static, analytic long tube, 0 -> 2 kV in 500 V steps, scored
# against the measured points in measured-voltage.csv (test_compare.c).
hfdea: 1
name: compare-analytic
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, step: 500 V, max: 2 kV}
study: static
model: analytic
compare: {file: measured-voltage.csv}
