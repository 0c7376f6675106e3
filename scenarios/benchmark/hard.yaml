# Benchmark suite: the hard soil of scenarios/hard.yaml (same soil parameters, argued there),
# driven at fixed slip 0.2 with a grousered wheel, travel refresh and slip sinkage on.
name: hard
soil:
  c1: 1.0e9
  c20: 5.0e7
  c2p: 1.0e9
  d: 5.0e10
  sigma_damp: 1.0e4
motion:
  travel_refresh: true
  slip_sinkage_k: 0.05
wheel:
  grousers:
    count: 20
    height: 0.005
experiment:
  slip: 0.2
