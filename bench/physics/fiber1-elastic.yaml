# Bench base (bench/physics/run.sh): the paper's fiber I, elastic (no Maxwell
# branches, so each case below adds one kind of internal variable alone),
# two 250 V steps of 2 s, no plots or fields.  The cases add to it with --set:
# material.dielectric_relaxation (Debye terms), electrodes.core_conductivity /
# outer_sheet_resistance (line unknowns).
hfdea: 1
name: bench-fiber1-elastic
geometry: {outer_radius: 235 um, inner_radius: 142 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, start: 0 V, step: 250 V, max: 500 V, dwell: 2 s, rise_time: 1 ms}
study: transient
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
output: {plots: false, fields: none, history_interval: 2 ms}
