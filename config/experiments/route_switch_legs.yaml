# A stop value of 300 with a crumb of 25, now with every route leg checked (issue: thesis-scale
# testbed, "no stalls"), on the calibration scenes only (large_flat 101-103, seeds 1-3; nothing
# here runs on the reported scenes 1-3). Declared in session 22, before any episode of this file
# ran.
#
# Why: in results/route_switch/ stop value 300 with a crumb of 25 raised mean AUC 3.8 % and
# brought six of nine runs' longest stall to 20 s or less, but one run stalled 160 s in route /
# turn / backtrack cycles; those runs were flown before frontier_route.validate_legs, which removes
# the route steps the vehicle refuses (results/legs_check/, now the default), and that variant
# plans twice as many routes as the default. This checks the two together.
#
# Rule (declared here): over the 9 runs, min_300_crumb_25_legs becomes the default (planner
# min_value 300, crumb_value 25) if its mean AUC is not more than 0.5 % below turns_1_legs' (the
# default since session 22), its longest stall below 90 % (max over the 9 runs) is not longer
# than turns_1_legs', it is better on at least one of the two (higher mean AUC or a shorter
# longest stall), and no run collides; otherwise the defaults stay. turns_1_legs repeats
# legs_check's runs (same config and seed: the same records; copy them into the sweep folder and
# the sweep skips them).
name: route_switch_legs
base_config: ../regimes/thesis.yaml
config:
  planner:
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    frontier_route:
      shift_cells: false
    min_value: 25.0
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
  - name: turns_1_legs
    config:
      planner: {turns_before_route: 1, frontier_route: {validate_legs: true}}
  - name: min_300_crumb_25_legs
    config:
      planner:
        turns_before_route: 1
        min_value: 300.0
        crumb_value: 25.0
        frontier_route: {validate_legs: true}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
