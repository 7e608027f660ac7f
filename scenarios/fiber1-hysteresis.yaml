# The paper's staircase on fiber I (Table 1 and Table 2 of the paper cited in
# README.md), up to 2 kV in 250 V steps of 5 s and back down, with the
# viscoelastic silicone of fiber1-staircase.yaml: at every level the strain at
# the end of the dwell lags the creep still to come (on the way up) or the
# recovery still to come (on the way down), so the falling branch lies above
# the rising one. plots/hysteresis.png draws the loop through the ends of the
# dwells and summary.json (hysteresis) gives its area -∮ε dV; with --set
# material.viscoelastic=[] the two branches coincide (area ~0).
#
# Values marked "paper" come from the paper; every other value is our choice
# and its comment says why (the fiber, load and material are those of
# fiber1-staircase.yaml, where each is discussed at length).
hfdea: 1
name: fiber1-hysteresis
description: Fiber I, 0.6 g load, 0 to 2 kV and back in 250 V steps of 5 s (hysteresis loop)
geometry:
  outer_radius: 235 um        # paper, Table 1
  inner_radius: 142 um        # paper, Table 1
  length: 20 mm               # not in the paper: a camera-tracked length (fiber1-staircase.yaml)
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}   # paper, Table 2
  bulk_modulus: 163.6 MPa     # not in the paper: 1000 mu0, nearly incompressible
  density: 1000 kg/m^3        # not in the paper: PDMS ~970 kg/m^3
  relative_permittivity: 2.8  # not in the paper (measured there, not given): typical PDMS
  # Not in the paper: our estimate of the silicone's relaxation, the same
  # two branches as fiber1-staircase.yaml (see there for the reasoning and
  # the literature); mu0 stays the relaxed modulus.
  viscoelastic:
    - {shear_modulus: 24.5 kPa, relaxation_time: 1 s}
    - {shear_modulus: 8.2 kPa, relaxation_time: 10 s}
core: {type: open}            # the paper's COMSOL model: traction-free bore
load:
  hanging_mass: 0.6 g         # paper
  # Not in the paper: air and rig losses on the weight (fiber1-staircase.yaml).
  mass_damping: 0.015 N s/m
protocol:
  type: staircase             # paper: increments of 250 V up to 2 kV
  start: 0 V
  step: 250 V
  max: 2 kV
  # Not in the paper (it steps up only): the same steps back down to 0 V,
  # which closes the strain-voltage loop.
  down: true
  dwell: 5 s                  # not in the paper: as fiber1-staircase.yaml
  rise_time: 1 ms             # not in the paper: a fast but finite switch
study: transient
# Not in the paper: the 1-D long-fiber model is the exact long tube with
# sliding ends and full electrodes (tests/transient: 1-D and 2-D agree), and
# the point here is the material; 4 quadratic elements through the wall.
model: long-fiber
mesh: {radial_elements: 4}
output:
  directory: out/fiber1-hysteresis
  history_interval: 5 ms      # not in the paper: 17000 rows, resolving the ringing
  fields: none
  plots: true
