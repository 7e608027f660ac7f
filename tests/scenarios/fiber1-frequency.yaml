# Frequency response of fiber I (scenarios/fiber1-frequency.yaml) with the
# long-fiber model: 1 kV + 50 V, both methods on a short band across the
# hanging mass's resonance.  The resonance of the small-signal run, the
# agreement of the two methods and one symbolic analysis for the whole sweep.
hfdea: 1
name: fiber1-frequency
description: Fiber I long-fiber frequency response, small-signal and time-domain
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  bulk_modulus: 163.6 MPa
  density: 1000 kg/m^3
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
study: frequency-response
model: long-fiber
mesh: {radial_elements: 4}
solver: {rtol: 1.0e-8}
frequency_response:
  method: both
  dc: 1 kV
  amplitude: 50 V
  frequencies: {from: 1 Hz, to: 20 Hz, points: 5, spacing: log}
  tolerance: 1.0e-6
  cycles: 200
output: {plots: false}
# Values computed by hfdea 0.1.0.
expect:
  - {quantity: summary.exit_status, value: 0, abs_tol: 0}
  - {quantity: summary.frequency_response.small_signal.resonance_frequency_Hz, value: 8.8563, rel_tol: 1.0e-3}
  - {quantity: summary.frequency_response.small_signal.solver.symbolic_analyses, value: 1, abs_tol: 0}
  - {quantity: summary.frequency_response.agreement.max_amplitude_rel_diff, value: 0, abs_tol: 1.0e-3}
  - {quantity: summary.frequency_response.agreement.max_phase_diff_deg, value: 0, abs_tol: 0.1}
  - {quantity: summary.frequency_response.time_domain.frequencies_not_periodic, value: 0, abs_tol: 0}
