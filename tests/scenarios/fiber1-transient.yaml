# Fiber I, long-fiber model, a short transient: two 1 s levels (0 V, 1 kV) with
# a damped hanging mass.  Checks the settled value and the history in between.
hfdea: 1
name: fiber1-transient
description: Fiber I, long-fiber transient, 0 -> 1 kV step
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, start: 0 V, step: 1 kV, max: 1 kV, dwell: 1 s, rise_time: 1 ms}
study: transient
model: long-fiber
mesh: {radial_elements: 4}
output: {history_interval: 5 ms, plots: false}
# Values computed by hfdea 0.1.0.
expect:
  # settles to the static long-fiber value at 1 kV (0.0033886104)
  - {quantity: steady.axial_strain, at: 1 kV, value: 0.00338861, rel_tol: 1.0e-4}
  - {quantity: summary.prestretch, value: 1.1251511, rel_tol: 1.0e-6}
  - {quantity: summary.rows.history, value: 401, abs_tol: 0}
  - {quantity: history.voltage_source_V, at: 0.5 s, value: 0, abs_tol: 1.0e-9}
  - {quantity: history.voltage_source_V, value: 1000, rel_tol: 1.0e-9}  # last row
  # mid-way between the rows at 1.200 s and 1.205 s, while the mass still rings
  - {quantity: history.axial_strain, at: 1.2025 s, value: 0.00330818, rel_tol: 1.0e-3}
  - {quantity: history.length_m, at: 0 s, value: 22.503022 mm, rel_tol: 1.0e-6}
