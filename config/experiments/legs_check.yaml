# Routes whose every leg passes the check the vehicle makes before flying it (issue: thesis-scale
# testbed, "no stalls"), on the calibration scenes only (large_flat 101-103, seeds 1-3; nothing
# here runs on the reported scenes 1-3). Declared in session 22, before any episode of this file
# ran.
#
# Why: the 290 s stall of results/retry_check/ (large_flat 103 seed 2) is a route whose second
# leg, a diagonal step of the route's grid between two traversable cell centres, was never
# checked: where no corner could be cut the route kept that step unchecked, and the vehicle's own
# check refused it (occupied voxels inside the safety margin, occupied all along: a debug run of
# that episode, session 22) every time it got there, 37 times. frontier_route.validate_legs
# checks each leg as the vehicle will, from its start, and searches again without a step that
# fails (planning/include/foresight/planning/frontier_route.h).
#
# Rule (declared here): over the 9 runs, turns_1_legs becomes the default (validate_legs true) if
# its mean AUC is not more than 0.5 % below turns_1's (the default) and its longest stall below
# 90 % (max over the 9 runs) is not longer than turns_1's, it is better on at least one of the two
# (higher mean AUC or a shorter longest stall), and no run collides; otherwise the default stays.
# turns_1 repeats turn_followup's runs (same config and seed: the same records; copy them into the
# sweep folder and the sweep skips them).
name: legs_check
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
  - name: turns_1_legs
    config:
      planner: {turns_before_route: 1, frontier_route: {validate_legs: true}}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
