# A thin free tube of viscoelastic silicone (neo-Hookean 100 kPa plus one
# Maxwell branch 100 kPa / 1 s, massless wall, no load) ramped at 10 V/s
# until it collapses: the transient ends on the rate-dependent pull-in
# (exit 3, an electromechanical_instability event), between the relaxed
# material's static pull-in (421.75 V, the exact long tube's fold) and the
# instantaneous modulus's (596.44 V).  tests/study/test_dynamic_pullin.c
# verifies the limits and the order of the rates.
hfdea: 1
name: dynamic-pullin
description: Thin viscoelastic tube ramped past its pull-in at 10 V/s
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
model: long-fiber
mesh: {radial_elements: 2}
output: {plots: false}
# Values computed by hfdea 0.1.0.
expect:
  - {quantity: summary.exit_status, value: 3, abs_tol: 0}
  - {quantity: summary.events.0.voltage_V, value: 465.565, rel_tol: 1.0e-4}
  - {quantity: summary.events.0.thickness_strain, value: -0.52412, rel_tol: 1.0e-3}
  - {quantity: summary.events.0.stability_test.determinant_flipped, value: 0, abs_tol: 0}
