# expect: 4:11 geometry
hfdea: 1
name: m
geometry: 5
material:
  hyperelastic: {model: neo-hookean, mu: 100 kPa}
  relative_permittivity: 2.8
load: {hanging_mass: 1 g}
