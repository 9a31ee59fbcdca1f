# SC-Explorer's flight regime (Schmid et al. 2022): 1 m/s, 1 m/s^2, 1.8 rad/s, a 0.35 m collision
# radius, segments of at most 2.5 m, 15-minute episodes. With the default 0.15 m margin the
# checked radius (0.5 m) exceeds half of a 0.9 m door, so the margin is 0.05 m here: 0.4 m
# checked. A partial config, as config/regimes/thesis.yaml.
#
# Since session 24, by the rule of config/experiments/sc_explorer_map_fix_stop25.yaml
# (results/sc_explorer_map_fix_stop25/, calibration scenes only), also:
# - 1.2 m doors: at 0.9 m the vehicle seldom passed a door and every planner stayed in its first
#   rooms (results/headline_sc_explorer/); the thesis regime keeps 0.9 m.
# - a start tolerance of 0.08 m: a band voxel's cube found inside the 0.35 m radius held the
#   vehicle in place for 490 s (large_flat 102 seed 2).
# - hit occupancy: a 3.4 cm desk top seen from its own height was carved free and flown into
#   (large_flat 102 seed 3).
# - the stop rule its checks flew, stop value 25 without a crumb: today's default (300, tuned
#   at 3 m/s) confined large_flat 102 seed 1 at 1 m/s (results/sc_explorer_map_fix/).
scene:
  door_width_m: 1.2
mapping:
  hit_occupancy: true
planner:
  max_extension_m: 2.5
  min_value: 25.0
  crumb_value: -1.0
  crumb_near_goal_m: 0.0
  traversability:
    safety_margin_m: 0.05
    start_tolerance_m: 0.08
  limits:
    max_speed_m_s: 1.0
    max_acceleration_m_s2: 1.0
    max_yaw_rate_rad_s: 1.8
simulator:
  vehicle:
    collision_radius_m: 0.35
episode:
  duration_s: 900
  eval_period_s: 10
