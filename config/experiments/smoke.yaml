# CI smoke sweep: two approaches, one small house, two seeds, 20 simulated seconds each.
name: smoke
base_config: ../default.yaml
config:
  ssc:
    model: unet2d
    weights: ../../models/unet2d_v2.pt
    num_threads: 1
approaches: [conventional, conservative]
gain_sets: [conventional]
scenes:
  - {preset: apartment, seed: 1, size_scale: 0.8}
seeds: [1, 2]
duration_s: 20
timeout_s: 600
