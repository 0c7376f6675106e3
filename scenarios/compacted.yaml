# Compacted sand (tamped). The parameters are of the order identified with `terraforce fit`
# from the public CMU press-in test of a smooth wheel (bulk density 1330 kg/m^3):
# c1 = 9.1e7, c20 = 1.35e6, c2p = 3.7e7 Pa/m^2, d = 8.6e8 (README, "Identification").
#
# For the default wheel (r = 0.125 m, b = 0.10 m) at 150 N: virgin sinkage about 12.5 mm,
# wheel-level virgin stiffness about 1.9e4 N/m, unloading stiffness about 5.7e5 N/m.
# Creep: d/c1 = 20 s, sinking about 0.01 mm/s at held load.
name: compacted
soil:
  c1: 1.0e8
  c20: 2.0e6
  c2p: 1.5e7
  d: 2.0e9
  sigma_damp: 5.0e3
