# Force-stroke of fiber I (scenarios/fiber1-force-stroke.yaml), small: the
# hanging mass swept 0.2 / 0.6 / 1.0 g, 0 / 1 / 2 kV at each, 4 x 2 mesh.
# A heavier weight stretches the fiber more and the actuation strain at a
# given voltage grows with the load (the wall is thinner).
hfdea: 1
name: fiber1-force-stroke-small
description: Fiber I, hanging mass 0.2, 0.6, 1.0 g, static 0 to 2 kV
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 1 kV, max: 2 kV}
study: sweep
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 2}
sweep:
  parameter: load.hanging_mass
  values: [0.2 g, 0.6 g, 1.0 g]
  inner_study: static
output: {plots: false}
expect:
  - {quantity: sweep.axial_strain, at: 2 kV, trend: increasing}
  - {quantity: sweep.axial_strain, at: 1 kV, trend: increasing}
  - {quantity: sweep.length_m, at: 0 V, trend: increasing}
  - {quantity: sweep.length_m, at: 2 kV, trend: increasing}
  - {quantity: sweep.clamp_force_N, at: 2 kV, trend: increasing}
