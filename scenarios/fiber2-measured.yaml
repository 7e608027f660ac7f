# Fiber II against the paper's measurement: the static 0 -> 2 kV staircase of
# fiber2-staircase.yaml (Table 1 and Table 2 of the paper; see that file for
# every value the paper does not give), scored against the measured axial
# strain at 2 kV (paper, Sec. 4: 2.5 %, scenarios/data/fiber2-measured.csv).
# summary.json gets "compare" (RMS and max deviation) and
# plots/strain_voltage.png the measured point.  For the transient run use
#   hfdea run scenarios/fiber2-staircase.yaml --set compare.file=data/fiber2-measured.csv
hfdea: 1
name: fiber2-measured
description: Fiber II, static 0 to 2 kV, scored against the measured 2.5 % at 2 kV
geometry:
  outer_radius: 303 um        # paper, Table 1 (fiber II)
  inner_radius: 222 um        # paper, Table 1 (fiber II)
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
compare: {file: data/fiber2-measured.csv}
output:
  directory: out/fiber2-measured
