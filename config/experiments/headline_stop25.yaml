# The headline's one positive result against the stronger baseline (declared session 18, before
# any episode of this file ran): conservative + thesis gain reached 75 % of the ceiling 14.4 %
# sooner [+4.5, +22.5] than conventional in config/experiments/headline.yaml, whose planners
# stop at planner.min_value 1. Session 17's stall tuning (config/experiments/stall_tuning.yaml,
# calibration scenes 101-103 only, conventional planner) chose 25, the default since: mean AUC
# 0.761 against 0.717 there. Does the thesis gain's lead hold when both planners stop at 25?
# Only the two groups of that claim: 2 groups x 3 scenes x 10 seeds = 60 episodes.
#
# Everything else is the headline's: regime, scenes, seeds, duration, network, threads,
# comparison times. Seeds: large_flat 1-3 are the reported scenes (never tuned on; the stop value
# was tuned on 101-103 with the conventional gain alone). The thesis gain discounts predicted
# space (beta 0.225 for a predicted-free voxel), so its values per second are lower than the
# conventional gain's on the same tree and it meets the same stop value sooner: that is part of
# what this study measures, not tuned away.
#
# Comparison times: 150, 300, 600 and 900 s, the headline's (the stop value 25 reached 90 % at
# 730 / 390 / 440 s on the calibration scenes, so 150 and 300 s still read mid-exploration).
# The sweep runs seed-major (seed 1 on every scene and group, then seed 2, ...): a partial run
# holds whole pairs, and a partial reading says how many.
name: headline_stop25
base_config: ../regimes/thesis.yaml
config:
  # The default stop value since session 17 (config/default.yaml), pinned so that a later default
  # change does not invalidate these records; crumb_value stays off (the default).
  planner:
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    min_value: 25.0
    # The turns in place before a frontier route this study ran with (4, the default until
    # config/experiments/turn_abandon_check.yaml chose 1, session 21).
    turns_before_route: 4
    # Routes as this study ran them: grid steps not cut over kept unchecked (validate_legs
    # false, the default until config/experiments/legs_check.yaml chose true, session 22).
    frontier_route:
      shift_cells: false
      validate_legs: false
  camera:
    num_threads: 1
  mapping:
    integrator:
      num_threads: 1
  ssc:
    model: unet2d
    weights: ../../models/unet2d_v2.pt
    num_threads: 1
    encoder:
      num_threads: 1
    grid_encoder:
      num_threads: 1
groups:
  - {approach: conventional, gain_set: conventional}
  - {approach: conservative, gain_set: ssc}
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
