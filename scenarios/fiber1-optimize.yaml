# Fiber I as a design question: which inner radius (outer radius fixed at the
# paper's 235 um, so the wall thins as it grows) gives the largest axial
# strain at 2 kV, if the fiber must not pull in below 2.5 kV and the true
# field at 2 kV must stay below 60 V/um?  The 60 V/um is an assumed working
# limit for the silicone (the paper gives no breakdown field).  The analytic
# long tube keeps each evaluation at a few milliseconds; the staircase goes to
# 4 kV so that the static continuation finds the pull-in (pullin_voltage_V).
# Writes optimized.yaml (the scenario at the optimum), path.csv (every
# accepted point), plots/objective.png and optimum/ (the optimum's run).
hfdea: 1
name: fiber1-optimize
description: Fiber I, the inner radius of largest strain at 2 kV under pull-in and field limits
geometry:
  outer_radius: 235 um        # paper, Table 1 (held)
  inner_radius: 142 um        # paper, Table 1: the start
  length: 20 mm               # as in fiber1-staircase.yaml
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}   # paper, Table 2
  density: 1000 kg/m^3
  relative_permittivity: 2.8  # see fiber1-staircase.yaml
load:
  hanging_mass: 0.6 g         # paper
protocol: {type: staircase, start: 0 V, step: 250 V, max: 4 kV}
study: optimize
model: analytic
optimize:
  objective: {quantity: axial_strain, at: 2 kV, goal: maximize}
  parameters: [{key: geometry.inner_radius, min: 50 um, max: 220 um}]
  constraints:
    - {quantity: pullin_voltage_V, min: 2.5 kV}
    - {quantity: max_field_V_m, at: 2 kV, max: 60 V/um}
output:
  directory: out/fiber1-optimize
