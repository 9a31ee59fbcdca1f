# Both thesis studies (§5.3 map combinations, §5.4 scene-completion gain), reduced to what one
# 2-core machine runs in about half an hour: the six approaches with the conventional gain,
# plus conservative and cautiously optimistic with the SSC gain; two houses, two seeds,
# 5 simulated minutes. 32 episodes (`--jobs 2`).
name: thesis_reduced
base_config: ../default.yaml
config:
  ssc:
    model: unet2d
    weights: ../../models/unet2d_v2.pt
    num_threads: 1
  episode:
    eval_period_s: 10              # times to 50/90 % coverage at 10 s resolution
groups:
  - {approach: conventional, gain_set: conventional}
  - {approach: conservative, gain_set: conventional}
  - {approach: conservative_plus, gain_set: conventional}
  - {approach: cautiously_optimistic, gain_set: conventional}
  - {approach: optimistic, gain_set: conventional}
  - {approach: over_optimistic, gain_set: conventional}
  - {approach: conservative, gain_set: ssc}
  - {approach: cautiously_optimistic, gain_set: ssc}
scenes:
  - {preset: house, seed: 1}
  - {preset: apartment, seed: 2}
seeds: [1, 2]
duration_s: 300
timeout_s: 3600
