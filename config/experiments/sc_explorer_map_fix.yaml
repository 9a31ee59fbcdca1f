# SC-Explorer's regime with 1.2 m doors and the two fixes traced in session 24, on the
# calibration scenes only (large_flat 101-103, seeds 1-3; nothing here runs on the reported
# scenes 1-3). Declared in session 24, before any episode of this file ran.
#
# Why: in results/sc_explorer_doors_shift/ (1.2 m doors and shifted route cells) two runs broke
# the rule below, and session 24 traced both from re-flown records (same config, same
# trajectories):
# - large_flat 102 seed 2 decided `done` from 408.5 s to the end at 0.768: the vehicle hovered at
#   0.965 m above a surface whose band voxel (centre 0.078 m in front of it, OCCUPIED by the
#   one-voxel rule) has a cube 0.348 m from the vehicle's centre, inside its 0.35 m radius, so
#   no point next to the vehicle passes the check and no segment, route or backtrack can start.
#   planner.traversability.start_tolerance_m lets the check at the vehicle's own position be the
#   radius less a tolerance, growing one for one with the distance (legs that move away pass).
#   0.08 m here: the map's occupied distance, how much nearer than the surface the band reaches.
#   With it that run (re-flown alone) explores to 0.921 at 900 s, no collision.
# - large_flat 102 seed 3 flew into a desk at 653.8 s: the desk's 3.4 cm top lies between two
#   voxel centres (2 and 2.6 cm from it) and was seen from its own height, so the rays through
#   both centres passed over or under it and the map held it FREE (+0.13..+0.32 m) although the
#   camera's points had fallen on its front face 10 or more times in each cube along the edge.
#   mapping.hit_occupancy marks every voxel a measured point fell in OCCUPIED for the planner
#   (test TsdfMap.WithHitOccupancy...: 17 of 17 edge columns carved free without, 0 with).
#
# The stop rule and route cells are today's defaults (stop value 300, crumb 25 within 3 m of a
# route's goal, shifted route cells), as a study of this regime would fly them.
#
# Rule (declared here): config/regimes/sc_explorer.yaml gets scene.door_width_m 1.2,
# planner.traversability.start_tolerance_m 0.08 and mapping.hit_occupancy true if every one of
# the 9 runs reaches a coverage of at least 0.60 at 900 s and no run collides; otherwise the
# regime stays as it is. T50 / T75 / T90, the longest stalls and the `done` decisions are
# reported either way.
name: sc_explorer_map_fix
base_config: ../regimes/sc_explorer.yaml
config:
  # SC-Explorer's regime 's stop rule as this file's runs flew it (today's default), pinned in session 24 when
  # config/experiments/sc_explorer_map_fix_stop25.yaml put 1.2 m doors, a start tolerance of
  # 0.08 m, hit occupancy and stop value 25 without a crumb into config/regimes/sc_explorer.yaml.
  planner:
    min_value: 300.0
    crumb_value: 25.0
    crumb_near_goal_m: 3.0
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
  - name: door_1_2_tolerance_hits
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
