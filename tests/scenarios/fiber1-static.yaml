# Fiber I (paper Table 1/2 constants, 0.6 g weight), static 0 -> 2 kV in 500 V
# steps on a small axisymmetric mesh.
hfdea: 1
name: fiber1-static
description: Fiber I, static, axisymmetric FEM, 0 to 2 kV
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 500 V, max: 2 kV}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
output: {plots: false}
# Values computed by hfdea 0.1.0 (the analytic long tube gives 0.014335 at 2 kV).
expect:
  - {quantity: steady.axial_strain, at: 2 kV, value: 0.0143412, rel_tol: 1.0e-4}
  - {quantity: steady.axial_strain, at: 1 kV, value: 0.00338861, rel_tol: 1.0e-4}
  - {quantity: steady.outer_radial_strain, value: 0.0069003, rel_tol: 1.0e-3}  # last row, 2 kV
  - {quantity: steady.thickness_strain, at: 2 kV, value: -0.0295444, rel_tol: 1.0e-3}
  # charge density inner/outer ~ deformed b/a = 1.614: same charge on a smaller electrode
  - {quantity: steady.inner_charge_density_C_m2, at: 2 kV, value: 7.45777e-4, rel_tol: 1.0e-3}
  - {quantity: steady.outer_charge_density_C_m2, at: 2 kV, value: 4.61975e-4, rel_tol: 1.0e-3}
  - {quantity: summary.prestretch, value: 1.1251511, rel_tol: 1.0e-6}
  - {quantity: summary.reference.length_m, value: 22.503022 mm, rel_tol: 1.0e-6}
  - {quantity: summary.levels.converged, value: 5, abs_tol: 0}
