# Fiber I driven by voltage past its electromechanical instability (pull-in,
# about 5.2 kV for the Table 2 constants): the static study must stop with
# exit 3, name the voltage bracket and keep every converged level.
hfdea: 1
name: pullin-voltage
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 2 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 0 kg/m^3          # weightless wall: the long-tube limit
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 6 kV}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 2}
output: {plots: false}
