# Fiber I (Table 1 and Table 2 of the paper cited in README.md) with the
# viscoelastic silicone of fiber1-staircase.yaml, driven slowly about a bias:
# V = 1.5 kV + 0.5 kV sin(2 pi 0.25 Hz t) for 8 cycles.  Near the branches'
# loss peak (0.15 Hz, fiber1-loss.yaml) the strain lags the voltage by a few
# degrees and traces an open loop in the strain-voltage plane:
# plots/hysteresis.png draws the last cycle, summary.json (hysteresis) gives
# its area -∮ε dV, the energy the source loses over it (∮V dq) and the phase
# lag of the strain.
#
# Values marked "paper" come from the paper; every other value is our choice
# and its comment says why (the fiber, load and material are those of
# fiber1-staircase.yaml, where each is discussed at length).
hfdea: 1
name: fiber1-sine
description: Fiber I, 0.6 g load, 1.5 kV + 0.5 kV sine at 0.25 Hz (strain-voltage loop, phase lag)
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
  # Not in the paper (it uses steps): a slow sine about a bias.  1.5 kV +-
  # 0.5 kV spans 1-2 kV, the paper's upper range; 0.25 Hz is near the loss
  # peak of the 1 s branch and far below the ~9 Hz ringing of the weight, so
  # the loop is the material's.  8 cycles (32 s, three times the slow
  # branch's 10 s) let the start-up transient die out before the last cycle.
  type: sine
  dc: 1.5 kV
  amplitude: 0.5 kV
  frequency: 0.25 Hz
  cycles: 8
study: transient
# Not in the paper: the 1-D long-fiber model is the exact long tube with
# sliding ends and full electrodes (tests/transient: 1-D and 2-D agree), and
# the point here is the material; 4 quadratic elements through the wall.
model: long-fiber
mesh: {radial_elements: 4}
output:
  directory: out/fiber1-sine
  history_interval: 5 ms      # not in the paper: 800 rows per cycle
  fields: none
  plots: true
