# The thesis gain's stop rule (declared session 19, before any episode of this file ran).
# At the stop value 25 (config/experiments/headline_stop25.yaml) conservative + thesis gain leads
# conventional (T75 of the ceiling 18.6 % sooner [+10.3, +26.9], AUC +5.0 % [+2.0, +8.1]) but ends
# 1.7 % lower [-4.9, +0.3]: one of its 30 runs (large_flat 2, seed 4) made no explore decision
# after 200 s and ended at 0.532. The stop value is in the conventional gain's units (unknown
# voxels per second); the thesis gain discounts predicted space (beta 0.225 for a predicted-free
# voxel), so near space the network has predicted its best branch falls below 25 while the tree
# could still measure plenty. planner.stop_gain: conventional judges "worth flying" by the
# conventional count on the same tree and still flies the thesis gain's best branch.
#
# One group, the headline_stop25 planner with that rule. Read against headline_stop25's records
# (report --baseline-from results/headline_stop25; --baseline conservative:ssc for the rule
# alone): same regime, scenes, seeds, duration, stop value, threads and network. Expected if the
# stuck run was the rule: large_flat 2 seed 4 explores past 200 s, end coverage no longer below
# conventional's; the early lead (T75, AUC first 300 s) about unchanged, since the rule only acts
# where the thesis gain's best branch is below 25.
#
# This is one declared comparison, not a search: whatever it shows, the default stays `own`
# here; a change of default would be decided on the calibration scenes (101-103).
#
# Seeds: large_flat 1-3 are the reported scenes (never tuned on); seeds 1-10. Comparison times:
# 150, 300, 600 and 900 s, the headline's (taken from headline_stop25's declaration).
name: stop_gain
base_config: ../regimes/thesis.yaml
config:
  planner:
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    min_value: 25.0
    # The turns in place before a frontier route this study ran with (4, the default until
    # config/experiments/turn_abandon_check.yaml chose 1, session 21).
    turns_before_route: 4
    stop_gain: conventional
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
    model: unet2d
    weights: ../../models/unet2d_v2.pt
    num_threads: 1
    encoder:
      num_threads: 1
    grid_encoder:
      num_threads: 1
groups:
  - {approach: conservative, gain_set: ssc}
scenes:
  - {preset: large_flat, seed: 1}
  - {preset: large_flat, seed: 2}
  - {preset: large_flat, seed: 3}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
duration_s: 900
timeout_s: 7200
