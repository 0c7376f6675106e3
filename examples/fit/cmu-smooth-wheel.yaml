# The CMU press-in wheel (robomechanics/3d-terramechanics, test 7): smooth rim 58 mm x 50 mm.
# Only the wheel, sigma_damp, z_g0 and dt matter to `fit`.
name: cmu-smooth-wheel
soil:
  sigma_damp: 1.0e4  # Pa, argued from the final hold: see README.md
wheel:
  radius: 0.058
  width: 0.05
experiment:
  dt: 0.001
