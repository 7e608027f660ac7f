# A small long-fiber transient used by test_transient_cli.c with --set
# overrides for each protocol and event.
hfdea: 1
name: transient-base
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
# protocol: set by each run (--set), starting from the defaults
study: transient
model: long-fiber
mesh: {radial_elements: 4}
output: {history_interval: 1 ms, plots: false}
