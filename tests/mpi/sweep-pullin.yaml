# The MPI test's sweep with a pull-in: the wall thickness of sweep.yaml to
# 2.5 kV, whose third value (30 um) pulls in near 1.62 kV: that point's status
# is pullin (its pull-in voltage located), and the sweep goes on to the
# fourth.  (A 17 um wall fails already at 0 V on this 2 x 2 mesh: the static
# solver's line search stalls at a residual of 5e-10.)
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
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2.5 kV}
study: sweep
model: axisymmetric
mesh: {radial_elements: 2, axial_elements: 2}
sweep:
  parameter: geometry.wall_thickness
  values: [93 um, 60 um, 30 um, 80 um]
  inner_study: static
output:
  directory: out/mpi-sweep-pullin
  plots: false
