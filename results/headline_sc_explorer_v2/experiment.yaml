# The headline study in SC-Explorer's regime, declared again (session 24) after the regime was
# changed by config/experiments/sc_explorer_map_fix_stop25.yaml (results/sc_explorer_map_fix_stop25/):
# 1.2 m doors, the planner's start tolerance 0.08 m, hit occupancy, and the stop rule the
# regime's checks flew (stop value 25, no crumb). Does scene completion make exploration
# faster, with identical safety? The conventional planner against three SSC-aware planners on
# the testbed's large_flat homes, paired by scene and seed, 15 simulated minutes. 4 groups x 3
# scenes x 10 seeds = 120 episodes. It supersedes headline_sc_explorer.yaml (paused at 15 of
# 120 episodes in session 22: every planner was confined to its first rooms by 0.9 m doors;
# results/headline_sc_explorer/), whose records are not pooled with this one.
#
# Seeds: large_flat scene seeds 1-3 are the reported scenes; nothing was tuned on them. Scene
# seeds 101-103 are the calibration / tuning scenes; every check of this regime (door width,
# shifted cells, start tolerance, hit occupancy, stop rule) ran there only. The scx gain runs at
# DESIGN.md's defaults (weights 1 / 1 / 0, no confidence weighting, measured occlusion),
# untuned.
#
# Comparison times, declared before any episode of this file ran: 150, 300, 600 and 900 s.
# From the regime's calibration runs with the fixes (results/sc_explorer_map_fix_stop25/, 9
# conventional runs on the calibration scenes): T50 173-341 s, T75 295-700 s, T90 585-824 s;
# coverage 0.30-0.46 at 150 s, 0.45-0.77 at 300 s, 0.69-0.91 at 600 s, 0.92-0.98 at 900 s. So
# the times lie before T50, around T50-T75, between T75 and T90, and at the end.
#
# Stop rule: every group flies the regime's (stop value 25, no crumb) with its own gain
# (stop_gain own, the default); the thesis gain's discounted values may stop it sooner (one
# stuck run in results/headline_stop25/), which is part of what this compares.
#
# Everything else is today's defaults (one quarter turn before a frontier route, validated
# legs, shifted route cells); the regime's new keys and these are pinned here, so that a later
# change of default or regime does not change this study mid-run. One thread per stage: run with
# `sweep --jobs 2` on two cores.
name: headline_sc_explorer_v2
base_config: ../regimes/sc_explorer.yaml
config:
  planner:
    min_value: 25.0
    crumb_value: -1.0
    crumb_near_goal_m: 0.0
    turns_before_route: 1
    traversability:
      start_tolerance_m: 0.08
    frontier_route:
      shift_cells: true
      validate_legs: true
  mapping:
    hit_occupancy: true
    integrator:
      num_threads: 1
  scene:
    door_width_m: 1.2
  camera:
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
  - {approach: conventional, gain_set: conventional}
  - {approach: conservative, gain_set: ssc}
  - {approach: conservative, gain_set: scx}
  - {approach: cautiously_optimistic, gain_set: scx}
scenes:
  - {preset: large_flat, seed: 1}
  - {preset: large_flat, seed: 2}
  - {preset: large_flat, seed: 3}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
duration_s: 900
timeout_s: 7200
record_maps: false
comparison:
  baseline: {approach: conventional, gain_set: conventional}
  times_s: [150, 300, 600, 900]
  resamples: 2000
  seed: 1
