# test_units.c (check_units): values and absolute tolerances in the quantity's own unit
# (fiber I, analytic, length held: blocked force 0.65535 mN at 2 kV).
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
  - {quantity: steady.blocked_force_N, at: 2 kV, value: 0.655 mN, rel_tol: 1 %}
  - {quantity: steady.blocked_force_N, at: 2 kV, value: 0.655 mN, abs_tol: 0.001 mN}
  - {quantity: steady.blocked_force_N, at: 2 kV, value: 0.655 mN, abs_tol: 0.1 uN}
  - {quantity: steady.blocked_force_N, at: 2 kV, value: 0.1 mN, abs_tol: 1 mN}
  - {quantity: steady.length_m, at: 2 kV, value: 22.5 mm, abs_tol: 10 um}
  - {quantity: steady.max_field_V_m, at: 2 kV, value: 20 V/um, rel_tol: 50 %}
  - {quantity: steady.axial_strain, at: 2 kV, value: 0, abs_tol: 1e-3 %}
