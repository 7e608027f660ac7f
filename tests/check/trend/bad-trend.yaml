# test_trend.c: every misuse of trend is a load error (exit 2)
hfdea: 1
name: check-bad-trend
geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}
material:
  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 0.6 g}
study: static
model: analytic
expect:
  - {quantity: steady.axial_strain, trend: upward}
  - {quantity: steady.axial_strain, trend: increasing, value: 0.01}
  - {quantity: sweep.axial_strain, at: 2 kV, value: 0.01}
  - {quantity: summary.prestretch, trend: increasing}
  - {quantity: steady.axial_strain, at: 2 kV, trend: increasing}
  - {quantity: sweep.axial_strain, at: 2 s, trend: increasing}
