# Thesis §5.3, Fig. 5.6-5.9: the six ways of combining the measured and predicted maps
# (Table 3.1), conventional gain, 15 simulated minutes, 10 seeds on three generated houses.
# 180 episodes: ~3 wall minutes each on 2 cores, so `--jobs 2` takes about 4.5 hours.
name: map_combination
base_config: ../default.yaml
config:
  ssc:
    model: unet2d
    weights: ../../models/unet2d_v2.pt
    num_threads: 1
  episode:
    eval_period_s: 10              # times to 50/90 % coverage at 10 s resolution
approaches: [conventional, conservative, conservative_plus, cautiously_optimistic, optimistic,
             over_optimistic]
gain_sets: [conventional]
scenes:
  - {preset: house, seed: 1}
  - {preset: apartment, seed: 2}
  - {preset: house, seed: 3}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
duration_s: 900
timeout_s: 7200
