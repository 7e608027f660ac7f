# The paper's Figure 8 (scenarios/fiber-inner-diameter.yaml), small: fiber I's
# 93 um wall and material at a constant 20 % prestretch, the inner radius
# swept 25 -> 400 um with the wall held, 0 / 1 / 2 kV on a 4 x 2 mesh.  The
# paper's trends at 2 kV: axial and outer radial strain rise with the inner
# diameter, the inner radial strain falls.
hfdea: 1
name: fiber-inner-diameter-small
description: Fig. 8 trends, inner radius swept at constant wall thickness, 2 kV
geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {prestretch: 1.2}
protocol: {type: staircase, start: 0 V, step: 1 kV, max: 2 kV}
study: sweep
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 2}
sweep:
  parameter: geometry.inner_radius
  values: [25 um, 50 um, 100 um, 200 um, 400 um]
  hold: geometry.wall_thickness
  inner_study: static
output: {plots: false}
expect:
  - {quantity: sweep.axial_strain, at: 2 kV, trend: increasing}
  - {quantity: sweep.outer_radial_strain, at: 2 kV, trend: increasing}
  - {quantity: sweep.inner_radial_strain, at: 2 kV, trend: decreasing}
  # the same at 1 kV
  - {quantity: sweep.axial_strain, at: 1 kV, trend: increasing}
  # the prestretch is solved for in every run: the weight grows with the section
  - {quantity: sweep.clamp_force_N, at: 0 V, trend: increasing}
