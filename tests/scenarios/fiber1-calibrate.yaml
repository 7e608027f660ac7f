# Fiber I's permittivity from its measured 4.1 % at 2 kV (the analytic twin of
# scenarios/fiber1-calibrate.yaml): the fit reproduces the point to round-off
# and has no degrees of freedom left for an uncertainty.
hfdea: 1
name: fiber1-calibrate
description: Fiber I, analytic, eps_r fitted to the paper's measured 2 kV point
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 2 kV}
study: calibrate
model: analytic
calibrate:
  parameters: [{key: material.relative_permittivity, min: 1.5, max: 20}]
  data: [{file: ../../scenarios/data/fiber1-measured.csv}]
output: {plots: false}
expect:
  - {quantity: summary.calibration.parameters.0.value, value: 7.01923, rel_tol: 1.0e-5}
  - {quantity: summary.calibration.degrees_of_freedom, value: 0, abs_tol: 0}
  - {quantity: summary.calibration.sum_of_squares, value: 0, abs_tol: 1.0e-20}
  - {quantity: summary.exit_status, value: 0, abs_tol: 0}
