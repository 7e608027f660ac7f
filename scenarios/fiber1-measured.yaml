# Fiber I against the paper's measurement: the static 0 -> 2 kV staircase of
# fiber1-staircase.yaml (Table 1 and Table 2 of the paper; see that file for
# every value the paper does not give), scored against the measured axial
# strain at 2 kV (paper, Sec. 4: 4.1 %, scenarios/data/fiber1-measured.csv).
# summary.json gets "compare" (RMS and max deviation) and
# plots/strain_voltage.png the measured point.  The paper gives no number for
# the measured radial strains.  For the transient main job use
#   hfdea run scenarios/fiber1-staircase.yaml --set compare.file=data/fiber1-measured.csv
hfdea: 1
name: fiber1-measured
description: Fiber I, static 0 to 2 kV, scored against the measured 4.1 % at 2 kV
geometry:
  outer_radius: 235 um        # paper, Table 1
  inner_radius: 142 um        # paper, Table 1
  length: 20 mm               # as in fiber1-staircase.yaml
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}   # paper, Table 2
  bulk_modulus: 163.6 MPa     # ~1000 mu0: nearly incompressible
  density: 1000 kg/m^3
  relative_permittivity: 2.8  # see fiber1-staircase.yaml
load:
  hanging_mass: 0.6 g         # paper; --unset load.hanging_mass --set load.prestretch=1.2: its 20 %
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}   # paper
study: static
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
compare: {file: data/fiber1-measured.csv}
output:
  directory: out/fiber1-measured
