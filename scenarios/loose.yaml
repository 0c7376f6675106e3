# Loose, freshly raked sand (planetary soil simulant, low bulk density).
#
# Choice of parameters, for the default wheel (r = 0.125 m, b = 0.10 m) at 150 N:
# - c20 = 2e5 Pa/m, c2p = 5e6 Pa/m^2: soft at the surface and hardening with depth; the
#   wheel sinks about 39 mm on the virgin curve (loose sand gives several cm at this load).
#   Wheel-level tangent stiffness on the virgin curve: about 7.6e3 N/m.
# - c1 = 1e7 Pa/m: elastic rebound about 1.5 mm at 150 N; unloading stiffness at wheel
#   level about 1e5 N/m (an order of magnitude above the virgin one, as in measured
#   loading/unloading cycles, Fig. 5 of the paper and the CMU press-in data).
# - d = 1e8 Pa s/m: creep time constant d/c1 = 10 s, sinking about 0.1 mm/s at held load.
# - sigma_damp = 5e3 Pa: no creep below about 1/3 of the working stress.
name: loose
soil:
  c1: 1.0e7
  c20: 2.0e5
  c2p: 5.0e6
  d: 1.0e8
  sigma_damp: 5.0e3
