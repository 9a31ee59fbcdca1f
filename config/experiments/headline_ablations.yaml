# Ablations of the headline study (issue: scene completion that can change a decision), on a
# subset of its pairs: what changes when the completion is fused only inside the camera's view
# (fusion.region: view; the headline fuses the whole volume), when the network runs on every
# frame (10 Hz; the headline runs it at 1 Hz), and with another network (the first training of
# the UNet2d, the thesis's PALNet; the headline runs the retrained models/unet2d_v2.pt). Same regime, scenes, seeds, duration and (but in the network variants) network as
# config/experiments/headline.yaml; the headline's own records are the `volume, 1 Hz` arm (same
# config but for thread counts, which do not change a record; same seed: the same episode).
# 3 groups x 5 variants x 3 scenes x 2 seeds = 90 episodes (timed in session 14 on a slower
# machine: the first two variants ~6 h on 2 cores, the network variants below ~12 h more; session
# 15 measured 900 s episodes at ~225 s wall, two at a time, so about 2.5x less); the conventional
# group does not use the completion, so its variants fly the headline's conventional
# trajectory and serve as the pairs' baseline in each variant).
#
# Why (session 10 traces of the first headline run, results/headline_yawlag_d223eb2/README.md,
# made before the session-14 flight fix): cautiously optimistic + scx collided at
# 1.2 s in large_flat 1 seed 2 after trusting voxels that a single out-of-view prediction had
# marked free (log-odds logit(0.45) = -0.2007, exactly hierarchical2's trust bound |L| >= 0.2007);
# with fusion.region: view the same episode flew 10 s without collision. The first UNet2d's
# free precision out of view on these homes is 95.4 % (eval-ssc, scene seeds 1-3, 24 views).
#
# Seeds: as the headline (reported scenes large_flat 1-3, nothing tuned on them; tuning scenes
# 101-103). Comparison times declared before any episode of this file ran (none has): 150, 300,
# 600 and 900 s, the headline's.
name: headline_ablations
base_config: ../regimes/thesis.yaml
config:
  # The planner's stop value this study ran with (planner.min_value 1, the default until
  # session 17's config/experiments/stall_tuning.yaml chose 25 for the studies that follow).
  planner:
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    min_value: 1.0
    # The turns in place before a frontier route this study ran with (4, the default until
    # config/experiments/turn_abandon_check.yaml chose 1, session 21).
    turns_before_route: 4
    # Routes as this study ran them: grid steps not cut over kept unchecked (validate_legs
    # false, the default until config/experiments/legs_check.yaml chose true, session 22).
    frontier_route:
      shift_cells: false
      validate_legs: false
  # One thread for every stage: run with `sweep --jobs 2` on two cores. Measured (session 11,
  # scripts/bench_throughput.sh, the same two 120 s large_flat episodes): 3.93 simulated s per
  # wall s for (jobs, threads) = (2, 1), 3.80 for (2, 2), 2.84 for (1, 2). Thread counts do not
  # change a record (the camera, the integrator and the encoders are deterministic per pixel /
  # block; checked byte for byte on those episodes).
  camera:
    num_threads: 1
  mapping:
    integrator:
      num_threads: 1
  ssc:
    model: unet2d
    # The shipped network, retrained for the testbed (models/README.md), as in headline.yaml
    # since its session-14 restart (the first headline run used models/unet2d.pt).
    weights: ../../models/unet2d_v2.pt
    num_threads: 1
    encoder:
      num_threads: 1
    grid_encoder:
      num_threads: 1
groups:
  - {approach: conventional, gain_set: conventional}
  - {approach: conservative, gain_set: scx}
  - {approach: cautiously_optimistic, gain_set: scx}
variants:
  - name: view_1hz
    config:
      fusion: {region: view}
  - name: volume_10hz
    config:
      ssc: {rate_hz: 10}
  # The network (declared session 12, before any episode of this file ran; re-declared session
  # 14 for the restarted headline, which runs the retrained models/unet2d_v2.pt): the first
  # training, models/unet2d.pt (the first headline run's network; models/README.md), and the
  # thesis's NYU PALNet (../shared/models/, next to a clone made for this project; ~3 s a forward
  # on one thread, so a 900 s episode takes ~45 min longer). The conventional group's trajectory
  # does not depend on the network; its runs score the completed map and pair with each variant.
  - name: unet2d_v1_1hz
    config:
      ssc: {weights: ../../models/unet2d.pt}
  - name: palnet_1hz
    config:
      ssc: {model: palnet, weights: ../../../shared/models/palnet_nyu.pt}
  # The scx gain's weight for unknown space (declared session 15, before any episode of this
  # file ran). The headline's scx runs DESIGN.md's default 0, as SC-Explorer's own planner config
  # does (ssc_planning/cfg/planners/sc_explorer.yaml: unobserved_weight 0.0; its evaluator's code
  # default is 1.0). With 0, a voxel neither measured nor predicted is worth nothing: in the
  # headline's first 40 episodes only 4.6 % / 6.7 % / 19.8 % of the measured map's unknown
  # explorable space had a prediction at 30 / 60 / 150 s (conservative + scx, metrics.csv's
  # predicted_unmeasured rows), so the gain was blind to the rest. This variant weighs unknown
  # space 1, like a predicted voxel: if the headline's scx lag is that blindness, it goes here.
  - name: scx_unknown_1
    config:
      planner: {gain: {scx: {unknown_weight: 1.0}}}
scenes:
  - {preset: large_flat, seed: 1}
  - {preset: large_flat, seed: 2}
  - {preset: large_flat, seed: 3}
seeds: [1, 2]
duration_s: 900
timeout_s: 10800
comparison:
  baseline: {approach: conventional, gain_set: conventional}
  times_s: [150, 300, 600, 900]
  resamples: 2000
  seed: 1
