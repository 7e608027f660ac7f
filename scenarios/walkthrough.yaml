# The README's walkthrough "Write your own scenario": a fiber that is not the
# paper's.  A thinner tube of a soft platinum-cured silicone (Ecoflex-like),
# glued into a capillary at each end (clamped ends), with the outer electrode
# kept clear of the glue (the middle 80 % of the length).  The partial
# electrode and the clamps are what the axisymmetric (2-D) model is for; the
# long-fiber and analytic models refuse them.
#
# Every value is our illustrative choice, not a measured fiber: replace them
# with your own.  Run time: about 4.5 s of CPU time (the README's table of
# examples; 12 to 15 s of wall-clock time on a loaded shared 2-core machine);
# `--set study=static --drop-unused` gives the equilibria in about a second.
hfdea: 1
name: walkthrough
description: Thin soft silicone tube, outer electrode on the middle 80 %, both ends clamped
geometry:
  inner_radius: 150 um        # bore 300 um across
  outer_radius: 200 um        # wall 50 um
  length: 10 mm               # free length between the two glue joints
material:
  # Ecoflex-like: initial shear modulus about 25 kPa; Gent's Jm = 50 stiffens
  # the rubber at large stretch.  Fit your own tensile data with `hfdea fit`.
  hyperelastic: {model: gent, mu: 25 kPa, Jm: 50}
  relative_permittivity: 2.8  # typical of silicones at low frequency
  # The wall weighs 0.55 mg, 1 % of the 50 mg weight.  A massless wall (only
  # the weight is inertial) spares the integrator the wall's own kHz axial
  # waves, which no output reads: 925 time steps instead of 3439.
  density: 0 kg/m^3
core: {type: open}            # the bore is open to the air: traction-free
ends: {top: clamped, bottom: clamped}   # glued: no radial motion at either end
electrodes:
  outer_coverage: [10 %, 90 %]          # from the bottom (Z = 0): 1 mm bare at each end
load:
  hanging_mass: 0.05 g
  # A linear drag on the weight (air, rig): its 12 Hz bounce overshoots a
  # step by 44 % (damping ratio about 0.25) and is within 1 % in 0.22 s.
  mass_damping: 0.002 N s/m
protocol:
  type: staircase
  start: 0 V
  step: 200 V
  max: 600 V                  # 12 V/um in the 50 um wall
  dwell: 0.5 s                # more than twice the 0.22 s settling
  rise_time: 1 ms
study: transient
model: axisymmetric
# 40 elements along the length: the axial strain within 0.6 % of a 320-element
# mesh, the radial strains at mid-length to 1e-9 (the README's mesh check).
mesh: {radial_elements: 4, axial_elements: 40}
