# Route grid cells shifted off their centres where the centre fails the check
# (planner.frontier_route.shift_cells; issue: thesis-scale testbed, "no stalls"), alone and with
# route_goal_crumb's stop rule, on the calibration scenes only (large_flat 101-103, seeds 1-3;
# nothing here runs on the reported scenes 1-3). Declared in session 23, before any episode of
# this file ran.
#
# Why: traced in session 23 (large_flat 102 seed 3, min_300_crumb_25_legs_near_3 of
# results/route_goal_crumb/, a debug build printing the route grid): the door from the corridor
# into two unseen rooms was measured free, but no cell of the 0.24 m route grid in it passed the
# 0.25 m check — two rows of cells straddle its centre line 0.12 m off, where the opening (0.9 m
# less the frame voxels the map marks occupied) lets a sphere pass only within ~0.08 m of the line.
# The rooms behind were known free and traversable but never reached by a route, so the planners
# that rely on routes (stop value 300) stalled there for 450 s; the default planner got in with
# its local tree. Unit test: FrontierRoute.WithShiftedCellsARouteThreadsADoorwayTwoRowsOfCellsStraddle.
#
# Rule (declared here): a variant passes if over its 9 runs its mean AUC is not more than 0.5 %
# below turns_1_legs' (the default since session 22), its longest stall below 90 % (max over the
# 9 runs) is not longer than turns_1_legs', it is better on at least one of the two (higher mean
# AUC or a shorter longest stall), and no run collides. Of the variants that pass, the one with
# the higher mean AUC becomes the default (turns_1_legs_shift: frontier_route.shift_cells true;
# min_300_crumb_25_legs_near_3_shift: that and planner min_value 300, crumb_value 25,
# crumb_near_goal_m 3); if none passes, the defaults stay. The issue's own target (no stall
# longer than 20 s) is reported either way. turns_1_legs repeats legs_check's runs (same config
# and seed: the same records; copy them into the sweep folder and the sweep skips them).
name: route_shift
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
  - name: turns_1_legs_shift
    config:
      planner: {turns_before_route: 1, frontier_route: {validate_legs: true, shift_cells: true}}
  - name: min_300_crumb_25_legs_near_3_shift
    config:
      planner:
        turns_before_route: 1
        min_value: 300.0
        crumb_value: 25.0
        crumb_near_goal_m: 3.0
        frontier_route: {validate_legs: true, shift_cells: true}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
