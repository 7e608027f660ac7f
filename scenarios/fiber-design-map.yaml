# The paper's Fig. 8 as a design map: fiber I's wall (93 um, held) and
# material, the inner radius swept against the prestretch (the hanging mass
# that gives it is solved for at every point), each point driven up a
# staircase past its pull-in.  points.csv gives every point's axial strain at
# 2 kV and its pull-in voltage, located by charge control to 1e-4;
# plots/map_axial_strain_at_2000V.png and plots/map_pullin_voltage_V.png draw
# them over the (inner radius, prestretch) plane.  The analytic long tube
# (the exact solution of a long fiber with full electrodes) is the design
# model: --set model=long-fiber (with a mesh and a bulk modulus) checks it.
hfdea: 1
name: fiber-design-map
description: Axial strain at 2 kV and pull-in voltage over inner radius x prestretch at a 93 um wall (paper, Fig. 8)
geometry:
  inner_radius: 142 um          # fiber I (Table 1); swept below
  wall_thickness: 93 um         # fiber I (Table 1); held while the inner radius varies
  length: 20 mm
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}   # Table 2
  density: 1000 kg/m^3
  relative_permittivity: 2.8    # thiol-ene silicone, see fiber1-staircase.yaml
load:
  prestretch: 1.2               # swept below
protocol: {type: staircase, start: 0 V, step: 250 V, max: 8 kV}
study: sweep
model: analytic
sweep:
  grid:
    geometry.inner_radius: [25 um, 50 um, 100 um, 150 um, 200 um, 300 um, 400 um, 600 um]
    load.prestretch: [1.05, 1.1, 1.2, 1.3, 1.4]
  hold: geometry.wall_thickness
  inner_study: static
  report_at: [2 kV]
  map: [axial_strain_at_2000V, pullin_voltage_V]
output:
  directory: out/fiber-design-map
