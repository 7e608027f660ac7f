# Fiber I with a sealed, liquid-filled core: the bore volume is fixed, so under
# voltage the wall cannot thin into the bore and the radii shrink (negative
# radial strains), unlike the open lumen of fiber1-static.yaml.
hfdea: 1
name: fiber1-sealed
description: Fiber I, sealed incompressible liquid core, static, axisymmetric, 0 to 2 kV
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 2 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
core: {type: sealed, liquid_density: 1000 kg/m^3, liquid_bulk_modulus: 0 Pa}
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 2 kV}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 2}
output: {plots: false}
# Values computed by hfdea 0.1.0: both radii shrink under voltage.
expect:
  - {quantity: steady.inner_radial_strain, at: 2 kV, value: -0.00667965, rel_tol: 1.0e-3}
  - {quantity: steady.outer_radial_strain, at: 2 kV, value: -0.00668279, rel_tol: 1.0e-3}
  - {quantity: steady.axial_strain, at: 2 kV, value: 0.01349435, rel_tol: 1.0e-4}
