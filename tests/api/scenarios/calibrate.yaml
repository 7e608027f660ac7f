# Fiber I's permittivity fitted to its measured 4.1 % at 2 kV
# (scenarios/fiber1-calibrate.yaml) on the exact long tube: cheap.
hfdea: 1
name: api-calibrate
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
  data: [{file: measured.csv}]
output: {directory: out/api-calibrate, plots: false}
