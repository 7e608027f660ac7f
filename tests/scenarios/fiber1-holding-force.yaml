# Blocked force of fiber I (scenarios/fiber1-holding-force.yaml): the 0.6 g
# loaded length held, 0 -> 2 kV in 250 V steps.  The force the holder carries
# falls with voltage, the blocked force rises (~V^2), the length stays.
hfdea: 1
name: fiber1-holding-force
description: Fiber I blocked force at the 0.6 g loaded length, 0 to 2 kV
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, fixed_length: true}
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 4}
output: {plots: false}
# Values computed by hfdea 0.1.0 (4 x 4 mesh).
expect:
  - {quantity: steady.blocked_force_N, trend: increasing}
  - {quantity: steady.clamp_force_N, trend: decreasing}
  - {quantity: steady.hold_force_N, trend: decreasing}
  - {quantity: steady.blocked_force_N, at: 2 kV, value: 6.553496e-4, rel_tol: 1.0e-4}
  # ~V^2 at small voltage: 1 kV gives ~1/4 of 2 kV (0.239: the wall thins)
  - {quantity: steady.blocked_force_N, at: 1 kV, value: 1.568001e-4, rel_tol: 1.0e-4}
  - {quantity: steady.axial_strain, at: 2 kV, value: 0, abs_tol: 1.0e-12}
  - {quantity: steady.length_m, at: 2 kV, value: 22.503022 mm, rel_tol: 1.0e-6}
