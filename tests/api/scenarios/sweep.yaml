# The paper's Fig. 8 in small: the inner radius swept at constant wall
# thickness, static levels of the exact long tube at each value.
hfdea: 1
name: api-sweep
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, step: 1 kV, max: 2 kV}
study: sweep
sweep:
  parameter: geometry.inner_radius
  values: [100 um, 150 um, 200 um]
  hold: geometry.wall_thickness
  inner_study: static
model: analytic
output: {directory: out/api-sweep, plots: false}
