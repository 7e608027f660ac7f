# Fiber I of the paper (its Table 1 and Table 2; the paper is cited in README.md): a hollow silicone
# fiber with an ionic-liquid core electrode and a carbon-grease outer electrode,
# hung with a 0.6 g weight and driven 0 -> 2 kV in 250 V steps.
#
# Values marked "paper" come from the paper; every other value is our choice
# and its comment says why.
#
# Run time: about 2.6 s of CPU time for the 45 s of simulated time (median of
# 5 on the idle machine, bench/README.md; on a loaded shared 2-core machine
# the wall-clock time is 1.5 to 3 times that).  `--set study=static --drop-unused` gives the
# equilibria at the same levels in about a second.
hfdea: 1
name: fiber1-staircase
description: Fiber I of Table 1, 0.6 g load, 0 to 2 kV in 250 V steps of 5 s
geometry:
  outer_radius: 235 um        # paper, Table 1
  inner_radius: 142 um        # paper, Table 1 (wall 93 um follows)
  # Not in the paper.  The fibers are microscale in section but were hung in
  # front of a camera and tracked by video (Tracker), which needs a length of
  # centimetres; 20 mm is a typical free length for such a rig.  Strains do not
  # depend on it for full-length electrodes (the long-tube limit).
  length: 20 mm
material:
  # paper, Table 2: two-parameter Mooney-Rivlin fit, mu0 = 2 (C10 + C01) = 163.6 kPa
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  # Not in the paper: ~1000 mu0 makes the silicone nearly incompressible
  # (Poisson's ratio 0.4995), as rubber is, while keeping the mixed u-p problem
  # well conditioned.
  bulk_modulus: 163.6 MPa
  # Not in the paper: PDMS is about 970 kg/m^3; 1000 is within 3 % and gravity
  # on the wall is tiny next to the 0.6 g weight anyway.
  density: 1000 kg/m^3
  # Measured by DRS in the paper but the number is not given.  Thiol-ene
  # cross-linked PDMS/silicone elastomers are typically 2.7-3.0 at low
  # frequency (Sylgard 184: 2.7-2.8); we take 2.8.
  relative_permittivity: 2.8
  # Not in the paper: the silicone's viscoelasticity, as two Maxwell branches
  # (generalized Maxwell model on the isochoric part, docs/viscoelasticity.md).
  # The Table 2 Mooney-Rivlin solid stays the long-time (relaxed) response:
  # static studies and the end of a long hold see mu0 = 163.6 kPa, a fast step
  # sees mu0 + 24.5 kPa + 8.2 kPa = 196.3 kPa (1.2 mu0).  Both shear moduli
  # are fractions of mu0 (0.15 and 0.05), so the branches scale with the
  # relaxed modulus: a published normalized Prony series g_i of the
  # instantaneous modulus G0 gives G_i = mu0 g_i / (1 - sum g).
  # The paper gives no relaxation data for its thiol-ene silicone, and no
  # published Prony series of a comparable silicone could be read for this
  # file: our literature search reached the abstracts, not the tables, of
  # Kunzemann, Doppelbauer, Preuer & Pechstein (2024), "Thermodynamically
  # consistent modelling of viscoelastic solids under finite strain" (a Prony
  # series fitted to DMTA master curves of Sylgard 184), and Liao, Hossain,
  # Yao, Navaratne & Chagnon (2020), "A comprehensive thermo-viscoelastic
  # experimental investigation of Ecoflex polymer" (relaxation and cyclic
  # dissipation of a soft addition-cured silicone).  The two values below are
  # therefore our estimate, to be replaced by a fit to the fibers' own
  # relaxation or DMA test: a sixth of the modulus relaxing in about a second
  # (creep within each 5 s dwell) and a twentieth over ten seconds (a slow
  # tail: the end of a dwell is not yet fully settled).  Their loss factor
  # peaks at tan(delta) ~ 0.07 near 0.15 Hz: a low-loss elastomer, as cured
  # silicones are, unlike the acrylic VHB that DEA creep studies use.
  # Switch them off with --set material.viscoelastic=[] (the elastic fiber).
  viscoelastic:
    - {shear_modulus: 24.5 kPa, relaxation_time: 1 s}
    - {shear_modulus: 8.2 kPa, relaxation_time: 10 s}
core: {type: open}            # the paper's COMSOL model: traction-free bore
ends: {top: sliding, bottom: sliding}
electrodes:
  outer_coverage: [0.0, 1.0]  # carbon grease over the whole length
  series_resistance: 0 ohm    # not in the paper: an ideal source
  leakage_conductivity: 0 S/m # not in the paper: an ideal dielectric
load:
  # paper: "pre-strained by 20% using a 0.6 g weight".  Note: with mu0 = 163.6 kPa
  # and fiber I's section pi (235^2 - 142^2) um^2 = 0.110 mm^2, the 0.6 g
  # weight (5.9 mN) gives a nominal stress of ~53 kPa, i.e. only ~12.5 % stretch
  # in this model, not the 20 % the paper reports.  To reproduce the paper's
  # condition instead, use `--unset load.hanging_mass --set load.prestretch=1.2` (hfdea then solves for
  # the mass that gives it).
  hanging_mass: 0.6 g
  gravity: 9.81 m/s^2
  # Not in the paper: the measured strains are settled values, so the weight
  # does settle within a level.  Air and rig losses are lumped into a linear
  # drag on the weight (the silicone's own losses are the branches above): 0.015 N s/m gives a damping ratio of ~0.2 for the
  # ~9 Hz mass-spring mode (k ~ 2 N/m, m = 0.6 g); it settles in ~0.1 s, far
  # inside the 5 s dwell, and does not change any steady value (the creep
  # of the viscoelastic branches goes on after it).
  mass_damping: 0.015 N s/m
protocol:
  type: staircase             # paper: increments of 250 V up to 2 kV
  start: 0 V
  step: 250 V
  max: 2 kV
  # Not in the paper: 5 s per level lets the hanging mass settle and the fast
  # branch (1 s) creep out before the next step, as the video recordings
  # did; the slow branch (10 s) still creeps at the end of a dwell, so
  # steady.csv holds end-of-dwell values a little below the static ones.
  dwell: 5 s
  # Not in the paper: 1 ms ramps between levels avoid an infinitely fast jump
  # while being much faster than the mechanical response.
  rise_time: 1 ms
  down: false
study: transient
model: axisymmetric
# Not in the paper (COMSOL mesh unknown): 4 quadratic elements through the
# 93 um wall give the radii to ~1e-6 (tests/model: the Q2 error falls as h^3.9).
# With sliding ends and full electrodes the section is uniform along the
# length, so 8 elements along the 20 mm carry the axial waves of the wall;
# refine (e.g. --set mesh.axial_elements=40) for partial electrodes or
# clamped ends, where end zones form.
mesh: {radial_elements: 4, axial_elements: 8, order: 2}
# Not in the paper: rtol 3e-5, chosen by the accuracy it keeps (bench/README.md,
# "The main job's tolerance"): against an rtol 1e-9 / atol 1e-13 run of this
# file, steady.csv's strains are within 1.3e-5 of their range and history.csv's
# within 3.5e-4 during the mass's ringing (budget 1e-4 and 1e-3; the paper's
# strains carry ~1e-2).  It takes 2126 IDA steps instead of 5818 at 1e-6;
# looser (1e-4) breaks the history's budget and saves little more.  Studies that check energy or convergence set their own.
solver: {rtol: 3.0e-5, atol: 1.0e-10, max_step: 0 s}
output:
  directory: out/fiber1-staircase
  history_interval: 2 ms      # 22500 rows over the 45 s staircase
  fields: [steps]             # one snapshot at the end of each level
  plots: true
