# A small sweep for the MPI test: fiber I's inner radius at constant wall
# thickness and 20 % prestretch (scenarios/fiber-inner-diameter.yaml), six
# values, a coarse uniform mesh, 0 -> 1 kV.
hfdea: 1
name: mpi-sweep
geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load:
  prestretch: 1.2
protocol: {type: staircase, start: 0 V, step: 250 V, max: 1 kV}
study: sweep
model: axisymmetric
mesh: {radial_elements: 2, axial_elements: 2}
sweep:
  parameter: geometry.inner_radius
  values: [50 um, 100 um, 150 um, 200 um, 300 um, 400 um]
  hold: geometry.wall_thickness
  inner_study: static
output:
  directory: out/mpi-sweep
  plots: false
