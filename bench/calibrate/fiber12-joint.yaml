# The bench's two-parameter calibration: one permittivity and one C10 for
# both of the paper's fibers at once (each measured 2 kV point in its file,
# fiber II's radii in its set:).  Two parameters make each Jacobian a batch
# of two evaluations, the smallest that --jobs 2 can share (the paper's own
# one-parameter fits have batches of one).  The fit ends with eps_r on its
# lower bound: no material explains both fibers (README, Calibration).
hfdea: 1
name: fiber12-joint
geometry: {outer_radius: 235 um, inner_radius: 142 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}   # paper, Table 2
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
protocol: {type: staircase, start: 0 V, step: 250 V, max: 2 kV}
study: calibrate
model: axisymmetric
mesh: {radial_elements: 4, axial_elements: 8}
calibrate:
  parameters:
    - {key: material.relative_permittivity, min: 1.5, max: 20}
    - {key: material.hyperelastic.C10, min: 5 kPa, max: 500 kPa, log: true}
  data:
    - {file: ../../scenarios/data/fiber1-measured.csv}
    - {file: ../../scenarios/data/fiber2-measured.csv,
       set: {geometry.outer_radius: 303 um, geometry.inner_radius: 222 um}}
  fd_step: 1e-6
output: {plots: false}
