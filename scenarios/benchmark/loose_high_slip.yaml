# Benchmark suite: loose soil at high slip (0.9). The slipping wheel excavates the soil under
# it (steady excavation k_s l_c s/(1-s) = 0.05 * 0.1 m * 9, about 45 mm, more than the 37 mm of
# plastic sinkage the load alone causes, and growing with l_c as the wheel sinks): the
# wheel digs in and the controller has to follow a surface that keeps receding.
name: loose_high_slip
soil:
  c1: 1.0e7
  c20: 2.0e5
  c2p: 5.0e6
  d: 1.0e8
  sigma_damp: 5.0e3
motion:
  travel_refresh: true
  slip_sinkage_k: 0.05
wheel:
  grousers:
    count: 20
    height: 0.005
experiment:
  slip: 0.9
