# The check turn_followup.yaml's rule asks for before its two winners are used together (issue:
# thesis-scale testbed, "no stalls"), on the calibration scenes only (large_flat 101-103, seeds
# 1-3; nothing here runs on the reported scenes 1-3). Declared in session 20, after
# turn_followup ran and before any episode of this file ran.
#
# Why: in results/turn_followup/ both rules passed: turns_1 (mean AUC 0.754 vs turns_4's 0.727,
# +3.6 %; longest stall 70 s vs 80 s) and turns_4_abandon_1 (0.7245, -0.4 %; 70 s). Its rule:
# "If a turns variant is adopted as well, the two together are run on these 9 scene-seeds before
# any reported study uses the pair."
#
# Rule (declared here): over the 9 runs, turns_1_abandon_1 becomes the default (both keys) if its
# mean AUC is not more than 0.5 % below turns_1's and its longest stall below 90 % (max over the
# 9 runs) is not longer than turns_1's; otherwise turns_1 alone becomes the default and
# abandon_after_drops stays 0. turns_1 and turns_4 repeat turn_followup's runs (same config and
# seed: the same records; copy them into the sweep folder and the sweep skips them).
name: turn_abandon_check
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
  - name: turns_4
    config:
      planner: {turns_before_route: 4}
  - name: turns_1_abandon_1
    config:
      planner: {turns_before_route: 1, frontier_route: {abandon_after_drops: 1}}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
