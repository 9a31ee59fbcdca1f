# SC-Explorer's flight regime (Schmid et al. 2022): 1 m/s, 1 m/s^2, 1.8 rad/s, a 0.35 m collision
# radius, segments of at most 2.5 m, 15-minute episodes. With the default 0.15 m margin the
# checked radius (0.5 m) exceeds half of a 0.9 m door, so the margin is 0.05 m here: 0.4 m
# checked, and doors of the generated homes stay passable (0.45 m half-width less the frame's
# voxels). A partial config, as config/regimes/thesis.yaml.
planner:
  max_extension_m: 2.5
  traversability:
    safety_margin_m: 0.05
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
