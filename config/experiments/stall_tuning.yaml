# Tuning the planner's stop rule (issue: thesis-scale testbed, "no stalls"), on the calibration
# scenes only (large_flat 101-103; nothing here runs on the reported scenes 1-3).
#
# Why (session 17, from the headline's committed records, results/headline/): before reaching
# 90 % coverage the conventional planner spends on average 77 s of its 585 s flying explore
# branches worth < 20 voxels per second and 68 s on branches worth 20-100, against ~2000 per
# second while it explores a room, plus 74 s turning in place; its longest interval without
# coverage gain below 90 % is 40-180 s (median 60 s). `planner.min_value` (1 voxel per second,
# the default) is the value below which it stops taking the local tree's branches and turns,
# then routes to the best frontier cluster (frontier_route.h). Crumbs of a few voxels a second
# keep it above that. This file measures higher stop values on the conventional planner.
#
# Declared before any episode of this file ran (session 17): the stop value that gives the
# largest mean coverage (AUC) over the 3 scenes (seed 1; seed 2 added if the two
# best are within 1 %) is kept as the default for the
# studies that follow, unless its longest stall below 90 % is longer than the current default's;
# the study files run so far pin the value they ran with (headline.yaml, its ablations).
# Compared in `foresight report`'s group table per variant (one group, four variants).
name: stall_tuning
base_config: ../regimes/thesis.yaml
config:
  planner:
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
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
    model: none  # the conventional planner reads no completion; none is run or scored
groups:
  - {approach: conventional, gain_set: conventional}
variants:
  - name: stop_1
    config:
      planner: {min_value: 1.0}
  - name: stop_25
    config:
      planner: {min_value: 25.0}
  - name: stop_100
    config:
      planner: {min_value: 100.0}
  - name: stop_400
    config:
      planner: {min_value: 400.0}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1]
duration_s: 900
timeout_s: 7200
