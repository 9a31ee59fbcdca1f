# Thesis §5.4, Fig. 5.10-5.11: the scene-completion gain, for the conservative and the
# cautiously optimistic approach, with and without it; 30 simulated minutes, 5 seeds, three
# houses, against the conventional planner. 90 episodes.
name: gain_study
base_config: ../default.yaml
config:
  ssc:
    model: unet2d
    weights: ../../models/unet2d_v2.pt
    num_threads: 1
  episode:
    eval_period_s: 10              # times to 50/90 % coverage at 10 s resolution
approaches: [conventional, conservative, cautiously_optimistic]
gain_sets: [conventional, ssc]
scenes:
  - {preset: house, seed: 1}
  - {preset: apartment, seed: 2}
  - {preset: house, seed: 3}
seeds: [1, 2, 3, 4, 5]
duration_s: 1800
timeout_s: 14400
