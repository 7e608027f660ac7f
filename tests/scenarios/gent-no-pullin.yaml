# A strongly strain-stiffening Gent wall (Jm = 3): the locking stretch removes
# the electromechanical instability, so voltage control reaches 10 kV -- about
# twice the pull-in voltage of the Mooney-Rivlin fiber I -- without pull-in.
hfdea: 1
name: gent-no-pullin
description: Gent Jm 3, fiber I section, static long-fiber model, 0 to 10 kV
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 2 mm}
material:
  hyperelastic: {model: gent, mu: 163.6 kPa, Jm: 3}
  bulk_modulus: 163.6 MPa
  density: 0 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 1 kV, max: 10 kV}
study: static
model: long-fiber
mesh: {radial_elements: 4}
output: {plots: false}
# Values computed by hfdea 0.1.0.
expect:
  - {quantity: summary.exit_status, value: 0, abs_tol: 0}
  - {quantity: summary.levels.converged, value: 11, abs_tol: 0}
  - {quantity: steady.axial_strain, at: 6 kV, value: 0.2606462, rel_tol: 1.0e-4}
  - {quantity: steady.axial_strain, at: 10 kV, value: 0.4579276, rel_tol: 1.0e-4}
