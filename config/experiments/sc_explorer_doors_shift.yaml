# sc_explorer_doors with the route grid's shifted cells (planner.frontier_route.shift_cells): the
# conventional planner in SC-Explorer's regime with 1.2 m doors, on the calibration scenes only
# (large_flat 101-103, seeds 1-3; nothing here runs on the reported scenes 1-3). Declared in
# session 23, before any episode of this file ran.
#
# Why: in results/sc_explorer_doors/ (1.2 m doors, session 23) eight of nine runs explored to
# 0.94-0.975 by 900 s (the 0.9 m runs stay at 0.31-0.43), but large_flat 102 seed 1 found no
# frontier route after 380 s and decided `done` to the end at 0.534, so by that file's rule the
# regime was not changed. That file's reasoning left out that a frame voxel the map marks occupied
# reaches up to 1.5 voxels into the opening: at a 0.40 m checked radius a 1.2 m door lets the
# vehicle's centre pass only within ~0.08 m of its centre line, and the route grid's nearest cell
# centre can lie 0.12 m off it (the same straddled doorway traced the same session in the thesis
# regime, results/route_goal_crumb/). shift_cells lets a cell stand at a point up to 0.096 m off
# its centre (steps of 0.048 m along x or y) where that point passes.
#
# Rule (declared here): config/regimes/sc_explorer.yaml gets scene.door_width_m 1.2 and
# planner.frontier_route.shift_cells true (the homes and routes of that regime's studies; the
# thesis regime keeps 0.9 m doors) if every one of the 9 runs reaches a coverage of at least 0.60
# at 900 s and no run collides; otherwise the regime stays as it is. T50 / T75 / T90 and the
# longest stalls are reported either way.
name: sc_explorer_doors_shift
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
  - name: door_1_2_shift
    config:
      scene: {door_width_m: 1.2}
      planner: {frontier_route: {shift_cells: true}}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
# Nothing here needs the maps (~250 MB an episode); the small files are committed.
record_maps: false
