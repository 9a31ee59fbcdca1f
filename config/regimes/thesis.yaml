# The thesis's flight regime (Tables 4.1-4.3): 3 m/s, 3 m/s^2, 2.6 rad/s, a 0.1 m collision
# radius, 15-minute episodes. A partial config: name it as an experiment's base_config (or a
# variant's), or pass it to `foresight explore --config`; every other key as config/default.yaml.
planner:
  limits:
    max_speed_m_s: 3.0
    max_acceleration_m_s2: 3.0
    max_yaw_rate_rad_s: 2.6
simulator:
  vehicle:
    collision_radius_m: 0.1
episode:
  duration_s: 900
  eval_period_s: 10             # T50/T75/T90 and stalls at 10 s resolution
