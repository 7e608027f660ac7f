# Robustness tests (tests/robustness): a long-fiber staircase that runs for
# a few tenths of a second (seconds under the sanitizers): 5 dwells of 1 s,
# 5000 history rows, long enough to be killed mid-dwell.  The checkpoint
# interval of 0.5 s (set by the tests) falls on the breakpoint at 1 s and
# between breakpoints.
hfdea: 1
name: robust-long
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 2 kV, dwell: 1 s, rise_time: 1 ms}
study: transient
model: long-fiber
mesh: {radial_elements: 4}
output: {history_interval: 1 ms, plots: false}
