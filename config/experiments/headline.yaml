# The headline study (issue: scene completion that can change a decision): does scene completion
# make exploration faster, with identical safety? The conventional planner against three
# SSC-aware planners on the testbed's large_flat homes, paired by scene and seed, in the thesis's
# flight regime, 15 simulated minutes. 4 groups x 3 scenes x 10 seeds = 120 episodes.
#
# Seeds: large_flat scene seeds 1-3 are the reported scenes; nothing was tuned on them. Scene
# seeds 101-103 are the calibration / tuning scenes (config/experiments/calibration.yaml); the
# scx gain runs at DESIGN.md's defaults (weights 1 / 1 / 0, no confidence weighting, measured
# occlusion), untuned.
#
# History: a first run of this file (13 episodes, results/headline_pilot_9333da6) was made before
# the TSDF's behind-surface limit and default frontier routing; its conventional baseline stalled
# in a room whose doorways the map had closed. The study restarted in session 8 with today's
# planner and map; no episode of the restart had run when the times below were (re)declared.
# That run (85 of 120 episodes, results/headline_yawlag_d223eb2) was stopped in session 14 when
# tracing its collisions showed that the vehicle could not fly the planner's turns (yaw lagging
# its reference by up to 133 degrees; fixed by a yaw acceleration limit and feed-forward). The
# study restarted in session 14 with the fix and with the network retrained for this testbed
# (models/unet2d_v2.pt, issue 23); the scenes, seeds, groups, duration and times are unchanged,
# and no episode of this run had run when this was written.
#
# Comparison times: 150, 300, 600 and 900 s (unchanged). Calibration behind them (tuning scene
# large_flat 101, thesis regime, conventional, seed 1, 900 s, with the behind-surface limit and
# routing): coverage 0.48 at 150 s, 0.78 at 300 s, 0.91 at 600 s, 0.98 at 900 s; T50 201 s, T75
# 241 s, T90 565 s. So 150 and 300 s read the planners mid-exploration, 600 s near the 90 % mark,
# 900 s near saturation (where only collisions and the last rooms differ); 300 s is also the
# early-AUC window.
name: headline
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
  # One thread for every stage: run with `sweep --jobs 2` on two cores (3.93 simulated s per wall
  # s against 3.80 for one episode on two threads, scripts/bench_throughput.sh, session 11).
  # Thread counts do not change a record.
  camera:
    num_threads: 1
  mapping:
    integrator:
      num_threads: 1
  ssc:
    model: unet2d
    # The shipped network, retrained for the testbed (models/README.md), for every episode of
    # this study family; the first run used the first training, models/unet2d.pt.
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
