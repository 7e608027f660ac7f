# The issue-16 peer cases (bench/peer/run_held.sh): fiber I of
# scenarios/fiber1-staircase.yaml held at 12.48 % prestretch, with the
# permittivity and the bulk modulus of the FEniCSx comparison (er = 4.7,
# kappa = 1e4 mu0), 0 to 2 kV in 250 V steps; run.sh sets the ends, the
# outer electrode's coverage and the mesh with --set.
hfdea: 1
name: fiber1-held
description: fiber I held at 12.48 % prestretch, er 4.7, kappa 1e4 mu0, 0 to 2 kV
geometry: {outer_radius: 235 um, inner_radius: 142 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 1.636 GPa     # 1e4 mu0
  density: 1000 kg/m^3
  relative_permittivity: 4.7
load: {prestretch: 1.1248, fixed_length: true}
ends: {top: sliding, bottom: sliding}
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 86}
output: {directory: out/fiber1-held, plots: false, fields: []}
