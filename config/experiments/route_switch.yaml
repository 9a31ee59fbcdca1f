# Routing to a distant frontier instead of flying small local gains (issue: thesis-scale testbed,
# "no stalls"), on the calibration scenes only (large_flat 101-103, seeds 1-3; nothing here runs
# on the reported scenes 1-3). Declared in session 22, before any episode of this file ran.
#
# Why: in 7 of turns_1's 9 calibration runs (results/retry_check/) the longest stall below 90 %
# is a window of explore decisions only (16-36 in a row): branches worth at least the stop value,
# 25 voxels per second, but far below the ~317 voxels per second that the recorded stall counts as
# a gain (0.1 % of the explorable space per 10 s). A higher stop value alone got stuck where small
# gains were all that was left and no route existed (results/stall_tuning/: 100 stalled 610 s on
# large_flat 102, 400 430 s on 103). With planner.crumb_value (session 17, never flown in an
# episode) a branch below the stop value is still flown when no frontier route is found, so a
# higher stop value now means: below it, turn once and route to the best frontier cluster if
# there is one, else fly the branch if it is worth the crumb value, else backtrack.
#
# Rule (declared here): over the 9 runs, a variant passes if its mean AUC is not more than 0.5 %
# below turns_1's (the default), its longest stall below 90 % (max over the 9 runs) is not longer
# than turns_1's, it is better on at least one of the two (higher mean AUC or a shorter longest
# stall), and no run collides. If both pass, the one with the higher mean AUC becomes the default
# (planner.min_value and planner.crumb_value 25); if none passes, the defaults stay. turns_1
# repeats turn_followup's runs (same config and seed: the same records; copy them into the
# sweep folder and the sweep skips them).
name: route_switch
base_config: ../regimes/thesis.yaml
config:
  planner:
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    min_value: 25.0
    # Routes for turns_1 as turn_followup ran them: grid steps not cut over kept unchecked
    # (validate_legs false, the default until legs_check.yaml chose true, session 22).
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
  - name: min_100_crumb_25
    config:
      planner: {turns_before_route: 1, min_value: 100.0, crumb_value: 25.0}
  - name: min_300_crumb_25
    config:
      planner: {turns_before_route: 1, min_value: 300.0, crumb_value: 25.0}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
