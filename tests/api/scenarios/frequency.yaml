# The small-signal frequency response of fiber I's 1-D radial model around
# 1 kV, five frequencies across the hanging-mass resonance.
hfdea: 1
name: api-frequency
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
  density: 1000 kg/m^3
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
study: frequency-response
model: long-fiber
mesh: {radial_elements: 4}
frequency_response:
  method: small-signal
  dc: 1 kV
  amplitude: 10 V
  frequencies: {from: 2 Hz, to: 30 Hz, points: 5, spacing: log}
output: {directory: out/api-frequency, plots: false, fields: none}
