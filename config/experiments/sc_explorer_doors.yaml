# Doors a vehicle of SC-Explorer's size can fly through (issue: scene completion that can change a
# decision, "a second file in SC-Explorer's regime"): the conventional planner in SC-Explorer's
# regime on the calibration scenes only (large_flat 101-103, seeds 1-3; nothing here runs on the
# reported scenes 1-3), with the generated homes' doors 1.2 m wide instead of 0.9 m. Declared in
# session 23, before any episode of this file ran.
#
# Why: in results/headline_sc_explorer/ (0.9 m doors) every planner stayed in its first rooms
# (12 of 15 runs end at 0.31-0.43 coverage, no frontier route found). The regime checks a radius
# of 0.40 m (collision radius 0.35 m + margin 0.05 m); the planning map marks a voxel occupied
# within one voxel (0.08 m) of a surface, so a door of width W leaves a band of
# (W - 2 x 0.08) / 2 - 0.40 m either side of its centre line where the vehicle's centre passes
# the check: -0.03 m at 0.9 m (no position passes), +0.12 m at 1.2 m. The route planner's grid
# (0.24 m cells) always has a cell centre within 0.12 m of any line along an axis, so 1.2 m is
# the narrowest door its routes always thread. A probe on large_flat 101 seed 1 (session 22,
# 300 s): 0.310 coverage with 0.9 m doors, 0.512 with 1.2 m and still exploring.
#
# Rule (declared here): config/regimes/sc_explorer.yaml gets scene.door_width_m 1.2 (the homes of
# that regime's studies; the thesis regime keeps 0.9) if every one of the 9 runs reaches a
# coverage of at least 0.60 at 900 s (not confined to the first rooms: the 0.9 m runs end at
# 0.31-0.43) and no run collides; otherwise the regime stays as it is and the route planner must
# centre its paths in doorways first. The runs' T50 / T75 / T90 and longest stalls are reported
# either way; the comparison times of the regime's headline study are then declared from them in
# its own file, before any of its episodes run.
name: sc_explorer_doors
base_config: ../regimes/sc_explorer.yaml
config:
  # SC-Explorer's regime as this file's runs were flown, pinned in session 24 when
  # config/experiments/sc_explorer_map_fix_stop25.yaml put 1.2 m doors, a start tolerance of
  # 0.08 m, hit occupancy and stop value 25 without a crumb into config/regimes/sc_explorer.yaml.
  planner:
    traversability:
      start_tolerance_m: 0.0
    # The stop rule and route cells this file's runs were flown with, pinned in session 23 when
    # config/experiments/route_shift.yaml made stop value 300 with a crumb of 25 near the
    # route's goal and shifted route cells the default: no crumb, cells at their centres.
    min_value: 25.0
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    frontier_route:
      shift_cells: false
  camera:
    num_threads: 1
  mapping:
    hit_occupancy: false
    integrator:
      num_threads: 1
  ssc:
    model: none  # the conventional planner reads no completion; none is run or scored
groups:
  - {approach: conventional, gain_set: conventional}
variants:
  - name: door_1_2
    config:
      scene: {door_width_m: 1.2}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
