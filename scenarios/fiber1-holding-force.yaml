# Holding (blocked) force of fiber I: the 0.6 g weight stretches the fiber,
# then its bottom end is held at that length and the voltage is stepped
# 0 -> 2 kV.  The wall wants to lengthen, so the force the holder must carry
# drops: blocked_force_N in steady.csv is that drop (the force the actuator
# could lift at zero stroke), clamp_force_N the force left in the top clamp.
# The paper (Sec. 4) names the holding force as something its model
# estimates "which is challenging to evaluate experimentally", without a
# number; see README.md for ours.
hfdea: 1
name: fiber1-holding-force
description: Fiber I blocked force at the 0.6 g loaded length, 0 to 2 kV in 250 V steps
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
  hanging_mass: 0.6 g         # paper: sets the length that is then held
  fixed_length: true          # hold that length: blocked force
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}
study: static
model: axisymmetric
# sliding ends, full electrodes: the section is uniform along the length
mesh: {radial_elements: 4, axial_elements: 4}
output:
  directory: out/fiber1-holding-force
