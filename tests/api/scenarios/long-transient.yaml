# A long transient of fiber I, axisymmetric (16 steps of 125 V held 5 s:
# 6 s of CPU time on the issue-16 solver, 42510 history rows), for stopping
# it early.
hfdea: 1
name: api-long-transient
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, step: 125 V, max: 2 kV, dwell: 5 s, rise_time: 1 ms}
study: transient
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
output: {directory: out/api-long-transient, plots: false, fields: none}
