# Example for `terraforce fit`: the soil the synthetic data are made with (and the fixed parts of
# the fit: wheel, sigma_damp, z_g0, experiment.dt). c1..d are ignored by `fit`.
name: fit-synthetic
soil:
  c1: 1.0e8       # Pa/m
  c20: 1.0e6      # Pa/m
  c2p: 5.0e7      # Pa/m^2
  d: 5.0e7        # Pa s/m: creep time constant d/c1 = 0.5 s
  sigma_damp: 1.0e4  # Pa: holds keep a force
wheel:
  radius: 0.125
  width: 0.10
sensor:
  noise_std: 1.5
  seed: 42
experiment:
  dt: 0.001
