# A thin viscoelastic tube (B/A 1.01, 100 kPa + a 100 kPa, 1 s Maxwell
# branch) ramped at 1e5 V/s past its instantaneous fold (596 V,
# tests/study/test_dynamic_pullin.c): the transient ends on the
# rate-dependent pull-in (under a second of CPU time).
hfdea: 1
name: api-dynamic-pullin
geometry: {inner_radius: 1 mm, outer_radius: 1.01 mm, length: 10 mm}
material:
  hyperelastic: {model: neo-hookean, mu: 100 kPa}
  viscoelastic: [{shear_modulus: 100 kPa, relaxation_time: 1 s}]
  bulk_modulus: 10 GPa
  density: 1000 kg/m^3
  relative_permittivity: 3
load: {hanging_mass: 0 kg}
protocol: {type: ramp, start: 0 V, max: 1 kV, rate: 1e5 V/s}
study: transient
model: long-fiber
mesh: {radial_elements: 2}
output: {directory: out/api-dynamic-pullin, plots: false, fields: none}
