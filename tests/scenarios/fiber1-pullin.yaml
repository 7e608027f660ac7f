# Fiber I driven by voltage past its electromechanical instability (pull-in at
# about 5.2 kV): the static study stops with exit 3.  The stop is part of the
# test (summary.exit_status), and the outputs written up to it are checked.
hfdea: 1
name: fiber1-pullin
description: Fiber I, weightless short wall, voltage control past pull-in
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 2 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 0 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 6 kV}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 2}
output: {plots: false}
# Values computed by hfdea 0.1.0.
expect:
  - {quantity: summary.exit_status, value: 3, abs_tol: 0}
  - {quantity: summary.events.0.last_converged, value: 5.211 kV, rel_tol: 2.0e-3}
  - {quantity: summary.levels.converged, value: 11, abs_tol: 0}
  - {quantity: steady.axial_strain, at: 5 kV, value: 0.1934643, rel_tol: 1.0e-4}
