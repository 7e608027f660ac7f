# The in-memory API tests: fiber I of the paper, the exact long tube, four
# static levels (a few milliseconds).
hfdea: 1
name: api-static
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, step: 500 V, max: 2 kV}
study: static
model: analytic
output: {directory: out/api-static, plots: false}
