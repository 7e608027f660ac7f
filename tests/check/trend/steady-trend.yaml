# test_trend.c: trends over the levels of steady.csv (analytic long tube,
# 0 -> 2 kV): a right trend passes, a wrong one fails, an unknown column is
# an ERROR.
hfdea: 1
name: check-steady-trend
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 2 kV}
study: static
model: analytic
output: {plots: false}
expect:
  - {quantity: steady.axial_strain, trend: increasing}
  - {quantity: steady.thickness_strain, trend: increasing}
  - {quantity: steady.axial_stain, trend: increasing}
  - {quantity: steady.thickness_strain, trend: decreasing}
