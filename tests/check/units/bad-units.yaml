# test_units.c (check_units): a unit of another dimension than the quantity's,
# and a percentage as an absolute tolerance of a force, are load errors (exit 2).
hfdea: 1
name: check-units
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, fixed_length: true}
protocol: {type: staircase, start: 0 V, step: 1 kV, max: 2 kV}
study: static
model: analytic
expect:
  - {quantity: steady.blocked_force_N, at: 2 kV, value: 0.655 mV, rel_tol: 1 %}
  - {quantity: steady.blocked_force_N, at: 2 kV, value: 0.1 mN, abs_tol: 1 %}
  - {quantity: steady.axial_strain, at: 2 kV, value: 2 kV}
  - {quantity: summary.hysteresis.loop_area_strain_V, value: 1 V}
  - {quantity: steady.newton_iterations, at: 2 kV, value: 3 s}
