# The same fiber under charge control: the equilibrium curve V(Q) passes its
# peak (the pull-in voltage) smoothly.
hfdea: 1
name: pullin-charge
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 2 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 0 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: charge, max: 24 nC, points: 49}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 2}
output: {plots: false}
