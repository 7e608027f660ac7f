# test_trend.c: trends over the runs of a sweep (analytic long tube, inner
# radius 50 -> 200 um at a constant 93 um wall and 20 % prestretch).
hfdea: 1
name: check-sweep-trend
geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {prestretch: 1.2}
protocol: {type: staircase, start: 0 V, step: 1 kV, max: 2 kV}
study: sweep
model: analytic
sweep:
  parameter: geometry.inner_radius
  values: [50 um, 100 um, 200 um]
  hold: geometry.wall_thickness
output: {plots: false}
expect:
  - {quantity: sweep.axial_strain, at: 2 kV, trend: increasing}
  - {quantity: sweep.inner_radial_strain, at: 2 kV, trend: increasing}
  - {quantity: sweep.axial_strain, at: 2.5 kV, trend: increasing}
  - {quantity: sweep.outer_radial_strain, trend: increasing}
