# Force-stroke lines of fiber I: the hanging mass is swept and, at every
# mass, the voltage stepped 0 -> 2 kV.  plots/force_stroke.png draws the
# elongation (from the unstretched length) against the weight, one line per
# voltage: the vertical gap between the 0 V and a voltage's line is the
# stroke under that load, the horizontal gap at one length the blocked force
# (compare fiber1-holding-force.yaml at the 0.6 g length).  plots/sweep_levels.png
# draws the actuation strain against the mass at each voltage.
hfdea: 1
name: fiber1-force-stroke
description: Fiber I, hanging mass 0.2 to 1.0 g, static 0 to 2 kV at each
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
  hanging_mass: 0.6 g         # paper; swept below
protocol: {type: staircase, start: 0 V, step: 500 V, max: 2 kV}
study: sweep
model: axisymmetric
# sliding ends, full electrodes: the section is uniform along the length
mesh: {radial_elements: 4, axial_elements: 4}
sweep:
  parameter: load.hanging_mass
  values: [0.2 g, 0.3 g, 0.4 g, 0.5 g, 0.6 g, 0.7 g, 0.8 g, 0.9 g, 1.0 g]
  inner_study: static
output:
  directory: out/fiber1-force-stroke
