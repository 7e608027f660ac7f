# Fiber I at its full 20 mm, with the wall's own weight, under charge
# control: the weight makes the axial tension grow towards the top, the hoop
# stretch there runs ahead near the peak (1.528 at the bottom, 1.548 at the
# top at the last level), and the charge path folds before V(Q) peaks, just
# below the long tube's peak voltage.  Weightless (density 0), the same
# fiber passes the peak like the 2 mm one (pullin-charge.yaml).
hfdea: 1
name: pullin-charge-fold
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: charge, max: 150 nC, points: 60}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
output: {plots: false}
