# Tuning the planner's turns in place (issue: thesis-scale testbed, "no stalls"), on the
# calibration scenes only (large_flat 101-103; nothing here runs on the reported scenes 1-3).
#
# Why (session 18, from results/stall_tuning/'s committed records at the stop value 25): until
# 90 % coverage the conventional planner spent 94 s of 517 s turning in place (mean of the 3
# runs) against 68 s on frontier routes: every time the tree has nothing worth the stop value,
# and again after every route that arrives where it still has nothing, it makes four quarter
# turns (~8 s) before it routes or backtracks. Its longest stall below 90 % was 70 / 50 / 20 s.
# `planner.turns_before_route` (4 until now) sets how many.
#
# Declared before any episode of this file ran (session 18): the number of turns with the
# largest mean coverage (AUC) over the 3 scenes (seed 1) becomes the default for the studies
# that follow if that AUC is at least 1 % above turns_4's and its longest stall below 90 % (the
# recorded definition, max over the scenes) is not longer than turns_4's; otherwise 4 stays.
# turns_4 is the stop_25 run of stall_tuning.yaml again (same config and seed: it must give the
# same record, a check of the build). Compared in `foresight report`'s group table per variant.
name: turn_tuning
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
  - name: turns_0
    config:
      planner: {turns_before_route: 0}
  - name: turns_1
    config:
      planner: {turns_before_route: 1}
  - name: turns_2
    config:
      planner: {turns_before_route: 2}
  - name: turns_4
    config:
      planner: {turns_before_route: 4}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1]
duration_s: 900
timeout_s: 7200
