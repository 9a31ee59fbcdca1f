# The headline study's second regime (issue: scene completion that can change a decision): does scene completion
# make exploration faster, with identical safety? The conventional planner against three
# SSC-aware planners on the testbed's large_flat homes, paired by scene and seed, in SC-Explorer's
# flight regime, 15 simulated minutes. 4 groups x 3 scenes x 10 seeds = 120 episodes.
#
# Seeds: large_flat scene seeds 1-3 are the reported scenes; nothing was tuned on them. Scene
# seeds 101-103 are the calibration / tuning scenes (config/experiments/calibration.yaml); the
# scx gain runs at DESIGN.md's defaults (weights 1 / 1 / 0, no confidence weighting, measured
# occlusion), untuned. One pilot pair on large_flat 101 (tuning scene, seed 1, 300 s) was run to
# check that every group runs; it is not part of the study.
#
# Comparison times, declared before any episode of this file ran (none has yet): 150, 300, 600
# and 900 s. Calibrated only in the thesis regime so far (large_flat 101, conventional, seed 1,
# with the behind-surface limit and frontier routing: 0.48 / 0.78 / 0.91 / 0.98 at these times);
# at a third of the speed this regime should read every time before saturation — the
# calibration experiment measures it.
name: headline_sc_explorer
base_config: ../regimes/sc_explorer.yaml
config:
  # SC-Explorer's regime as this file's runs were flown, pinned in session 24 when
  # config/experiments/sc_explorer_map_fix_stop25.yaml put 1.2 m doors, a start tolerance of
  # 0.08 m, hit occupancy and stop value 25 without a crumb into config/regimes/sc_explorer.yaml.
  scene:
    door_width_m: 0.9
  # The headline's planner stop value (the family runs one planner) (planner.min_value 1, the default until
  # session 17's config/experiments/stall_tuning.yaml chose 25 for the studies that follow).
  planner:
    traversability:
      start_tolerance_m: 0.0
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    min_value: 1.0
    # And the turns and route rule the family ran with (the defaults when this file was
    # declared), so that a later change of default (config/experiments/turn_abandon_check.yaml)
    # does not change this study's planner mid-run. Pinned in session 20 before any episode of
    # this file finished: the expanded configs are unchanged.
    turns_before_route: 4
    # Routes as this study ran them: grid steps not cut over kept unchecked (validate_legs
    # false, the default until config/experiments/legs_check.yaml chose true, session 22).
    frontier_route:
      shift_cells: false
      validate_legs: false
      abandon_after_drops: 0
  # One thread for every stage: run with `sweep --jobs 2` on two cores. Measured (session 11,
  # scripts/bench_throughput.sh, the same two 120 s large_flat episodes): 3.93 simulated s per
  # wall s for (jobs, threads) = (2, 1), 3.80 for (2, 2), 2.84 for (1, 2). Thread counts do not
  # change a record (the camera, the integrator and the encoders are deterministic per pixel /
  # block; checked byte for byte on those episodes).
  camera:
    num_threads: 1
  mapping:
    hit_occupancy: false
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
  - {approach: conservative, gain_set: ssc}
  - {approach: conservative, gain_set: scx}
  - {approach: cautiously_optimistic, gain_set: scx}
scenes:
  - {preset: large_flat, seed: 1}
  - {preset: large_flat, seed: 2}
  - {preset: large_flat, seed: 3}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
duration_s: 900
timeout_s: 7200
comparison:
  baseline: {approach: conventional, gain_set: conventional}
  times_s: [150, 300, 600, 900]
  resamples: 2000
  seed: 1
