# A short transient of fiber I's 1-D radial model: two 250 V steps held
# 50 ms each (a second or so).
hfdea: 1
name: api-transient
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
  density: 1000 kg/m^3
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: staircase, step: 250 V, max: 500 V, dwell: 50 ms, rise_time: 1 ms}
study: transient
model: long-fiber
mesh: {radial_elements: 4}
output: {directory: out/api-transient, plots: false, fields: none}
