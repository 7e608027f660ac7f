# test_command.c: pull-in (exit 3) without an expectation on summary.exit_status:
# the stop is a FAIL line of its own, and the levels written before it are
# still checked (the 5 kV one passes).
hfdea: 1
name: check-stopped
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
expect:
  - {quantity: steady.axial_strain, at: 5 kV, value: 0.1934643, rel_tol: 1.0e-4}
