# The MPI test's sweep with a pull-in: the wall thickness of sweep.yaml, whose
# third value (17 um) pulls in near 880 V: that point's status is pullin (its
# pull-in voltage located), and the sweep goes on to the fourth.
hfdea: 1
name: mpi-sweep-pullin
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
  parameter: geometry.wall_thickness
  values: [93 um, 60 um, 17 um, 80 um]
  inner_study: static
output:
  directory: out/mpi-sweep-pullin
  plots: false
