# Hard, strongly pre-compacted ground (crusted or cemented regolith).
#
# For the default wheel (r = 0.125 m, b = 0.10 m) at 150 N: virgin sinkage only about 1.6 mm,
# wheel-level virgin stiffness about 1.5e5 N/m, unloading stiffness about 2e6 N/m: two orders
# of magnitude above the loose soil, which is what makes a fixed-gain force controller
# either sluggish on sand or unstable here.
# Creep: d/c1 = 50 s.
name: hard
soil:
  c1: 1.0e9
  c20: 5.0e7
  c2p: 1.0e9
  d: 5.0e10
  sigma_damp: 1.0e4
