# The inner radius of largest 2 kV strain under a pull-in limit
# (scenarios/fiber1-optimize.yaml) on the exact long tube, a short search.
hfdea: 1
name: api-optimize
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, step: 500 V, max: 4 kV}
study: optimize
model: analytic
optimize:
  objective: {quantity: axial_strain, at: 2 kV, goal: maximize}
  parameters: [{key: geometry.inner_radius, min: 50 um, max: 220 um}]
  constraints: [{quantity: pullin_voltage_V, min: 2.5 kV}]
  max_evaluations: 12
output: {directory: out/api-optimize, plots: false}
