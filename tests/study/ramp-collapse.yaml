# Review 3, F18: fiber I as an elastic long fiber with its 0.6 g weight and
# 0.015 N s/m drag, ramped at 10 kV/s to 6 kV, past its static pull-in
# (5.21 kV): the inertial wall crosses its fold at about 5.39 kV and runs
# away for 33 ms more, to thousands of percent strain, before Newton fails.
# tests/study/test_ramp_collapse.c sets protocol.rate.
hfdea: 1
name: ramp-collapse
geometry: {outer_radius: 235 um, inner_radius: 142 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}
protocol: {type: ramp, rate: 10 kV/s, max: 6 kV}
study: transient
model: long-fiber
output: {plots: false}
