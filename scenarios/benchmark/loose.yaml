# Benchmark suite: the loose soil of scenarios/loose.yaml (same soil parameters, argued there),
# driven at fixed slip 0.2 with a grousered wheel, travel refresh and slip sinkage on.
name: loose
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
  slip: 0.2
