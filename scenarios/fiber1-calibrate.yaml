# Fiber I: which permittivity explains the measured 4.1 % axial strain at 2 kV?
# The static 0 -> 2 kV staircase of fiber1-measured.yaml (Table 1 and Table 2
# of the paper; see fiber1-staircase.yaml for every value the paper does not
# give), calibrated on that one measured point (data/fiber1-measured.csv).
# One number identifies one parameter: the permittivity here, or equally a
# modulus (the strain at small fields goes as eps V^2 / mu, so the data fix
# only their ratio; README, "Calibration").  With one point and one parameter
# there are no residual degrees of freedom: the fit is exact and carries no
# uncertainty, which summary.json says.  Writes calibrated.yaml, the scenario
# at the fitted permittivity, and data-1/, the fitted run.
hfdea: 1
name: fiber1-calibrate
description: Fiber I, the permittivity fitted to the measured 4.1 % at 2 kV
geometry:
  outer_radius: 235 um        # paper, Table 1
  inner_radius: 142 um        # paper, Table 1
  length: 20 mm               # as in fiber1-staircase.yaml
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}   # paper, Table 2
  bulk_modulus: 163.6 MPa     # ~1000 mu0: nearly incompressible
  density: 1000 kg/m^3
  relative_permittivity: 2.8  # the start: see fiber1-staircase.yaml
load:
  hanging_mass: 0.6 g         # paper; --unset load.hanging_mass --set load.prestretch=1.2: its 20 %
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}   # paper
study: calibrate
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
calibrate:
  parameters: [{key: material.relative_permittivity, min: 1.5, max: 20}]
  data: [{file: data/fiber1-measured.csv}]
  fd_step: 1e-6               # above the FEM's round-off in the strain
output:
  directory: out/fiber1-calibrate
