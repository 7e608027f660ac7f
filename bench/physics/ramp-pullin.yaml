# Bench of the rate-dependent pull-in's detection (bench/physics/run.sh): the
# tube of tests/study/test_dynamic_pullin.c (A = 1 mm, B = 1.01 mm, one
# Maxwell branch 100 kPa / 1 s on 100 kPa neo-Hookean, massless wall) ramped
# at 10 V/s until it collapses at 465.6 V (exit 3).  With
# --set protocol.max=460V it stops just below: the difference is the
# collapse's steps and the stability test.
hfdea: 1
name: bench-ramp-pullin
geometry: {inner_radius: 1 mm, outer_radius: 1.01 mm, length: 10 mm}
material:
  hyperelastic: {model: neo-hookean, mu: 100 kPa}
  viscoelastic: [{shear_modulus: 100 kPa, relaxation_time: 1 s}]
  bulk_modulus: 10 GPa
  density: 0 kg/m^3
  relative_permittivity: 3
load: {hanging_mass: 0 kg}
protocol: {type: ramp, start: 0 V, max: 1 kV, rate: 10 V/s}
study: transient
model: axisymmetric
mesh: {radial_elements: 2, axial_elements: 8}
output: {plots: false, fields: none}
