# Two points of the long transient (long-transient.yaml: 6 s of CPU time
# each), for stopping a sweep whose points run in worker processes.
hfdea: 1
name: api-long-sweep
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, step: 125 V, max: 2 kV, dwell: 5 s, rise_time: 1 ms}
study: sweep
sweep:
  parameter: load.hanging_mass
  values: [0.5 g, 0.6 g]
  inner_study: transient
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
output: {directory: out/api-long-sweep, plots: false, fields: none}
