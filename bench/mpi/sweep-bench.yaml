# The sweep of the MPI speed-up measurement (bench/mpi/run.sh): the paper's
# inner-diameter study (scenarios/fiber-inner-diameter.yaml) with 12 values
# and an 8 x 160 mesh (17 146 unknowns), so that each point costs well over
# MPI's start-up.
hfdea: 1
name: mpi-sweep-bench
geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load:
  prestretch: 1.2
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}
study: sweep
model: axisymmetric
mesh: {radial_elements: 8, axial_elements: 160}
sweep:
  parameter: geometry.inner_radius
  values: [50 um, 75 um, 100 um, 125 um, 150 um, 175 um, 200 um, 250 um, 300 um, 350 um, 400 um, 500 um]
  hold: geometry.wall_thickness
  inner_study: static
output:
  directory: out/mpi-sweep-bench
  plots: false
