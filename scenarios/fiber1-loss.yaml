# The loss peak of fiber I (Table 1 and Table 2 of the paper cited in
# README.md) with the viscoelastic silicone of fiber1-staircase.yaml: a
# small-signal frequency response at 1 kV + 50 V from 5 mHz to 20 Hz, across
# the branches' range (relaxation times 1 s and 10 s) and the ~9 Hz resonance
# of the weight. Below the resonance the strain lags the voltage by the loss
# angle of the silicone; the lag peaks where the 1 s branch dissipates most
# (near 1/(2 pi sqrt(tau tau_r)), docs/viscoelasticity.md).  summary.json
# gives the loss peak (frequency_response.small_signal.loss_peak),
# plots/loss.png the storage (in-phase) and loss (quadrature) parts of the
# actuation and the lag, plots/bode.png the Bode plot.
#
# Values marked "paper" come from the paper; every other value is our choice
# and its comment says why (the fiber, load and material are those of
# fiber1-staircase.yaml, where each is discussed at length).
hfdea: 1
name: fiber1-loss
description: Fiber I, 0.6 g load, 1 kV + 50 V small-signal response from 5 mHz to 20 Hz (loss peak)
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
  mass_damping: 0.015 N s/m   # not in the paper: air and rig losses (fiber1-staircase.yaml)
# No protocol: a frequency response drives the fiber with its own sine (below).
study: frequency-response
# Not in the paper: the 1-D long-fiber model is the exact long tube with
# sliding ends and full electrodes, and the point here is the material.
model: long-fiber
mesh: {radial_elements: 4}
frequency_response:
  # Not in the paper: the exact linearization, one complex solve per
  # frequency.  A time-domain run (`both`) at 5 mHz would integrate for
  # hours; tests/frequency checks the two methods agree at the loss peak.
  method: small-signal
  dc: 1 kV                    # not in the paper: mid-range bias
  amplitude: 50 V             # not in the paper: small (the response is linear in it)
  frequencies: {from: 5 mHz, to: 20 Hz, points: 60, spacing: log}
output:
  directory: out/fiber1-loss
  fields: none
  plots: true
