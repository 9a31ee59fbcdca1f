# The turn tuning's follow-up (issue: thesis-scale testbed, "no stalls"), on the calibration
# scenes only (large_flat 101-103; nothing here runs on the reported scenes 1-3). Declared in
# session 19, before any episode of this file ran.
#
# Why: config/experiments/turn_tuning.yaml (seed 1, results/turn_tuning/) found fewer quarter
# turns in place before a frontier route explore faster (mean AUC 0.790 / 0.783 / 0.784 / 0.761
# for 0 / 1 / 2 / 4 turns), but its declared rule kept 4: its pick, 0 turns, stalled 90 s against
# 70 s. 1 and 2 turns passed both of its criteria (AUC +2.9 / +3.1 %, longest stall 40 s) on one
# seed per scene. This file asks whether that holds over three seeds.
#
# Rule (declared here): over the 9 runs per variant (3 scenes x seeds 1-3), the variant with the
# larger mean AUC of turns_1 and turns_2 becomes the default for the studies that follow if its
# mean AUC is at least 1 % above turns_4's and its longest stall below 90 % (the recorded
# definition, the max over the 9 runs) is not longer than turns_4's; otherwise the other of the
# two is tried by the same test; otherwise 4 stays. Seed 1 repeats turn_tuning's runs of these
# variants (same config and seed: the same records, a check of the build). Compared in
# `foresight report`'s group table per variant.
#
# Amended in session 20, before any episode of this file ran: a fourth variant, turns_4_abandon_1
# (planner.frontier_route.abandon_after_drops 1: a goal whose route was given up once counts as
# reached). Why: stop_gain's large_flat 1 seed 10 (a reported scene, read only as a diagnosis)
# alternated 450 s between two points 0.34 m apart, re-planning a route whose next leg failed its
# check each time. Rule for it (declared here): abandon_after_drops 1 becomes the default if, over
# its 9 runs against turns_4's, its longest stall below 90 % is shorter and its mean AUC is not
# more than 0.5 % below. If a turns variant is adopted as well, the two together are run on these
# 9 scene-seeds before any reported study uses the pair.
name: turn_followup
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
  - name: turns_2
    config:
      planner: {turns_before_route: 2}
  - name: turns_4
    config:
      planner: {turns_before_route: 4}
  - name: turns_4_abandon_1
    config:
      planner: {turns_before_route: 4, frontier_route: {abandon_after_drops: 1}}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
