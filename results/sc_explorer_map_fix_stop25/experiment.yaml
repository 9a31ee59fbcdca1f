# sc_explorer_map_fix with the stop rule its regime's earlier checks flew: the conventional
# planner in SC-Explorer's regime, 1.2 m doors, start tolerance 0.08 m and hit occupancy, on the
# calibration scenes only (large_flat 101-103, seeds 1-3; nothing here runs on the reported
# scenes 1-3). Declared in session 24 after sc_explorer_map_fix, before any episode of this file
# ran.
#
# Why: sc_explorer_map_fix flew today's stop rule (stop value 300, crumb 25 within 3 m of a
# route's goal), tuned in the thesis regime at 3 m/s (results/route_shift/). A branch's value is
# voxels per second of flight, so at this regime's 1 m/s it reads about a third as much, and
# large_flat 102 seed 1 turned, routed and backtracked until it decided `done` from 412.8 s at
# 0.347 (976 `done` decisions). Re-flown alone as a diagnosis with the stop rule of
# sc_explorer_doors and sc_explorer_doors_shift (stop value 25, no crumb) and the same fixes, it
# explored to 0.948 at 900 s with no collision (that run is one of this file's nine; the sweep
# flies it again).
#
# Rule (declared here): config/regimes/sc_explorer.yaml gets scene.door_width_m 1.2,
# planner.traversability.start_tolerance_m 0.08, mapping.hit_occupancy true and this stop rule
# (planner.min_value 25, crumb_value -1, crumb_near_goal_m 0) if every one of the 9 runs reaches
# a coverage of at least 0.60 at 900 s and no run collides; otherwise the regime stays as it is.
# T50 / T75 / T90, the longest stalls and the `done` decisions are reported either way.
name: sc_explorer_map_fix_stop25
base_config: ../regimes/sc_explorer.yaml
config:
  planner:
    min_value: 25.0
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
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
  - name: door_1_2_tolerance_hits_stop_25
    config:
      scene: {door_width_m: 1.2}
      planner: {traversability: {start_tolerance_m: 0.08}}
      mapping: {hit_occupancy: true}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
