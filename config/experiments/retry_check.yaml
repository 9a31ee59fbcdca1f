# Giving up a frontier route's goal, with the goals given up tried again once nothing else is
# left (issue: thesis-scale testbed, "no stalls"), on the calibration scenes only (large_flat
# 101-103, seeds 1-3; nothing here runs on the reported scenes 1-3). Declared in session 21,
# before any episode of this file ran.
#
# Why: planner.frontier_route.abandon_after_drops 1 breaks a diagnosed 450 s route/backtrack
# cycle (results/stop_gain/, large_flat 1 seed 10: a voxel inside the safety margin that flips
# with the viewpoint) but, with 1 turn, made one calibration run give up every reachable
# frontier by 720 s at 0.86 coverage and stall 170 s (results/turn_abandon_check/, large_flat
# 103 seed 2), so it stayed 0. frontier_route.retry_abandoned sets the goals given up aside
# instead, and tries them all again when no other frontier is left.
#
# Rule (declared here): over the 9 runs, turns_1_abandon_1_retry becomes the default (abandon 1,
# retry true) if its mean AUC is not more than 0.5 % below turns_1's (the default) and its
# longest stall below 90 % (max over the 9 runs) is not longer than turns_1's, and it is better
# on at least one of the two (higher mean AUC or a shorter longest stall); otherwise the
# defaults stay. turns_1 repeats turn_followup's runs and turns_1_abandon_1 turn_abandon_check's
# (same config and seed: the same records; copy them into the sweep folder and the sweep
# skips them).
name: retry_check
base_config: ../regimes/thesis.yaml
config:
  planner:
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    min_value: 25.0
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
  - name: turns_1
    config:
      planner: {turns_before_route: 1}
  - name: turns_1_abandon_1
    config:
      planner: {turns_before_route: 1, frontier_route: {abandon_after_drops: 1}}
  - name: turns_1_abandon_1_retry
    config:
      planner:
        turns_before_route: 1
        frontier_route: {abandon_after_drops: 1, retry_abandoned: true}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
