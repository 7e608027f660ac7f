# The paper's inner-diameter study (Figure 8): fiber I's wall (93 um) and
# material, a constant 20 % prestretch (the mass is solved for at every
# diameter), 0 -> 2 kV, and the inner radius swept with the wall thickness
# held.  Expected trends at 2 kV: the axial strain rises and then levels off,
# the outer radial strain rises, the inner radial strain falls.
hfdea: 1
name: fiber-inner-diameter
description: Inner-diameter study at constant wall thickness and 20 % prestretch (paper, Fig. 8)
geometry:
  inner_radius: 142 um          # fiber I (Table 1); swept below
  wall_thickness: 93 um         # fiber I (Table 1); held while the inner radius varies
  length: 20 mm                 # as in fiber1-staircase.yaml
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}   # Table 2
  bulk_modulus: 163.6 MPa       # ~1000 mu0: nearly incompressible
  density: 1000 kg/m^3
  relative_permittivity: 2.8    # thiol-ene silicone, see fiber1-staircase.yaml
load:
  prestretch: 1.2               # the paper's condition: "pre-strained by 20 %"
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}
study: sweep
model: axisymmetric
# sliding ends and full electrodes: the section is uniform, 4 elements along
# the length suffice
mesh: {radial_elements: 4, axial_elements: 4}
sweep:
  parameter: geometry.inner_radius
  values: [25 um, 50 um, 100 um, 150 um, 200 um, 300 um, 400 um, 600 um]
  hold: geometry.wall_thickness
  inner_study: static
output:
  directory: out/fiber-inner-diameter
