# Robustness tests (tests/robustness): a long-fiber staircase that runs for
# about a second of wall time, long enough to be killed mid-dwell.  The
# checkpoint interval (set by the tests) of 0.5 s falls on the breakpoints
# at 3 s, 9 s and between them.
hfdea: 1
name: robust-long
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 2 kV, dwell: 3 s, rise_time: 1 ms}
study: transient
model: long-fiber
mesh: {radial_elements: 4}
output: {history_interval: 1 ms, plots: false}
