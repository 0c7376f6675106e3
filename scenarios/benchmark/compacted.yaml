# Benchmark suite: the compacted soil of scenarios/compacted.yaml (same soil parameters, argued there),
# driven at fixed slip 0.2 with a grousered wheel, travel refresh and slip sinkage on.
name: compacted
soil:
  c1: 1.0e8
  c20: 2.0e6
  c2p: 1.5e7
  d: 2.0e9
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
