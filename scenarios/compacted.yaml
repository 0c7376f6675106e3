# Compacted sand (tamped). The parameters are close to those identified from the public
# CMU press-in tests (bulk density 1330 kg/m^3): at 30 mm depth they give the measured
# ~75 kPa and an unloading slope c1 of order 1e8 Pa/m.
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
