# Creep and recovery of fiber I (Table 1 and Table 2 of the paper cited in
# README.md) with the viscoelastic silicone of fiber1-staircase.yaml: 2 kV
# switched on, held 20 s, switched off, held 20 s.  The axial strain jumps
# (the instantaneous part, set by the unrelaxed modulus mu0 + G1 + G2), then
# creeps towards the relaxed value (the delayed part); after the step off it
# recovers the same way. plots/step_response.png marks both parts of each
# step; summary.json (step_response) gives them per level.
#
# Values marked "paper" come from the paper; every other value is our choice
# and its comment says why (the fiber, load and material are those of
# fiber1-staircase.yaml, where each is discussed at length).
hfdea: 1
name: fiber1-creep
description: Fiber I, 0.6 g load, 2 kV on for 20 s then off for 20 s (creep and recovery)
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
  # Not in the paper: air and rig losses on the weight (fiber1-staircase.yaml);
  # the ~9 Hz ringing decays to 1 % in 0.37 s, the settle time after which
  # the strain reached counts as the instantaneous part.
  mass_damping: 0.015 N s/m
protocol:
  # Not in the paper (it steps up only): one step of the paper's top voltage
  # and back.  A staircase from 0 V with one 2 kV step and `down` gives the
  # three levels 0 V, 2 kV, 0 V.
  type: staircase
  start: 0 V
  step: 2 kV
  max: 2 kV
  down: true
  # Not in the paper: 20 s per level, twice the slow branch's 10 s, so the
  # creep and the recovery are mostly (but visibly not entirely) done.
  dwell: 20 s
  rise_time: 1 ms             # not in the paper: a fast but finite switch
study: transient
# Not in the paper: the 1-D long-fiber model is the exact long tube with
# sliding ends and full electrodes (tests/transient: 1-D and 2-D agree), and
# the point here is the material; 4 quadratic elements through the wall.
model: long-fiber
mesh: {radial_elements: 4}
output:
  directory: out/fiber1-creep
  history_interval: 5 ms      # not in the paper: 12000 rows, resolving the ringing
  fields: none
  plots: true
