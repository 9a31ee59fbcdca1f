# Where does the thesis gain's lead come from? (declared session 19, before any episode of this
# file ran.) Conservative + thesis gain is the one SSC-aware planner that beats conventional here:
# at the stop value 25 it reaches 75 % of the ceiling 18.6 % sooner [+10.3, +26.9] and has a
# 5.0 % larger mean coverage [+2.0, +8.1] (config/experiments/headline_stop25.yaml, 30 pairs). The
# headline's ablations (headline_ablations.yaml) ran only the scx planners, so nothing yet says
# which part of the completion that lead needs. Two of those ablations, now on this planner:
#
#   view_1hz       the completion fused only inside the camera's view (fusion.region: view),
#                  the thesis code's behaviour: in-view predictions are measured by the same
#                  frame, so what the gain can discount is only what lies occluded in view.
#                  If the lead stays, it does not need predictions outside the frustum.
#   unet2d_v1_1hz  the first training of the shipped network (models/unet2d.pt) instead of the
#                  retrained one (unet2d_v2.pt; on held-out large_flat homes v2 is the better of
#                  the two, models/README.md). If the lead stays with other predictions of the same
#                  volumes, it follows where volumes lie more than what they say.
#
# Read against headline_stop25.yaml, whose records are the reference: the same regime, scenes,
# seeds, duration, stop value, threads and network (the v2 network's whole-volume runs are its
# conservative-ssc group; its conventional group is the baseline). Only the planner with the
# thesis gain runs here, so each variant pairs by scene and seed with both of that file's groups
# (results/thesis_gain_ablations/compare.py). The conventional planner's trajectory does not
# depend on the completion and is not re-flown.
#
# Seeds: large_flat 1-3 are the reported scenes (never tuned on; the stop value was tuned on
# 101-103 with the conventional gain alone); seeds 1-10 as there. Comparison times: 150, 300,
# 600 and 900 s, the headline's. The sweep runs seed-major: a partial run holds whole seeds.
name: thesis_gain_ablations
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
variants:
  - name: view_1hz
    config:
      fusion: {region: view}
  - name: unet2d_v1_1hz
    config:
      ssc: {weights: ../../models/unet2d.pt}
scenes:
  - {preset: large_flat, seed: 1}
  - {preset: large_flat, seed: 2}
  - {preset: large_flat, seed: 3}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
duration_s: 900
timeout_s: 7200
