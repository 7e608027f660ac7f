# Robustness tests (tests/robustness): a small axisymmetric staircase with a
# VTK snapshot at the end of every dwell, so that history.csv, fields/ and
# fields.pvd are all being written when the run is killed or checkpointed.
hfdea: 1
name: robust-axi
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, start: 0 V, step: 250 V, max: 1 kV, dwell: 0.2 s, rise_time: 1 ms}
study: transient
model: axisymmetric
mesh: {radial_elements: 1, axial_elements: 4}
output: {history_interval: 1 ms, fields: steps, plots: false}
