seed: 2
scene:
  file: ""
  seed: 3
  preset: large_flat
  size_scale: 1
  min_ceiling_height_m: 2.5
  max_ceiling_height_m: 3
  exterior_wall_thickness_m: 0.20000000000000001
  interior_wall_thickness_m: 0.12
  door_width_m: 1.2
  door_height_m: 2.0499999999999998
  furniture_density: 1
  small_objects_per_surface: 1.5
  start_clearance_m: 0.5
  min_start_height_m: 1
  max_start_height_m: 1.5
ground_truth:
  voxel_size_m: 0.080000000000000002
camera:
  width: 640
  height: 480
  hfov_deg: 89.999999999999986
  rate_hz: 10
  max_depth_m: 10
  num_threads: 1
  mount_position_m: [0.29999999999999999, 0, 0]
  mount_rpy_deg: [0, -0, 0]
  noise:
    enabled: true
    sigma_a_m: 0.0011999999999999999
    sigma_b_per_m: 0.0019
    sigma_z0_m: 0.40000000000000002
    dropout_start_deg: 70
    dropout_full_deg: 88
simulator:
  physics_dt_s: 0.002
  collision_policy: stop
  collision_debounce_s: 0.5
  vehicle:
    mass_kg: 1.5
    inertia_kgm2: [0.035000000000000003, 0.035000000000000003, 0.065000000000000002]
    arm_length_m: 0.215
    thrust_coefficient: 8.5485800000000001e-06
    torque_coefficient: 1.3678000000000001e-07
    max_rotor_speed_rad_s: 995
    min_rotor_speed_rad_s: 0
    motor_time_constant_up_s: 0.012500000000000001
    motor_time_constant_down_s: 0.025000000000000001
    rotor_drag_coefficient: 8.0642800000000007e-05
    collision_radius_m: 0.34999999999999998
  controller:
    position_gain: [6, 6, 6]
    velocity_gain: [4.7000000000000002, 4.7000000000000002, 4.7000000000000002]
    attitude_gain: [144, 144, 16]
    angular_rate_gain: [19.199999999999999, 19.199999999999999, 6.4000000000000004]
    max_position_error_m: 1
    max_tilt_deg: 50
    min_vertical_accel_g: 0.29999999999999999
    max_desired_rate_rad_s: 4
    drag_feedforward: true
mapping:
  truncation_m: 0.32000000000000001
  min_weight: 0.0001
  occupied_distance_m: 0
  scoring_occupied_distance_m: 0
  hit_occupancy: true
  integrator:
    min_range_m: 0.10000000000000001
    max_range_m: 5
    carve_beyond_max_range: true
    weighting: inverse_square
    behind_surface_m: 0.23999999999999999
    weight_dropoff: true
    dropoff_epsilon_m: 0
    max_weight: 10000
    normal_projection: true
    surface_point_updates: true
    num_threads: 1
ssc:
  model: unet2d
  weights: /work/main/models/unet2d_v2.pt
  num_threads: 1
  rate_hz: 1
  view_min_range_m: 0.10000000000000001
  view_max_range_m: 5
  placement:
    forward_offset_m: 0
    lateral_offset_m: 0
    floor_voxels_below: 1
  encoder:
    margin_m: 0.23999999999999999
    min_depth_m: 0.5
    max_depth_m: 8
    sample_offset: 0.5
    num_threads: 1
  grid_encoder:
    truncation_m: 0.40000000000000002
    min_depth_m: 0.10000000000000001
    max_depth_m: 8
    num_threads: 1
fusion:
  strategy: weighted
  region: volume
  p_occupied_const: 0.67500000000000004
  p_free_const: 0.45000000000000001
  p_scfusion: 0.51000000000000001
  clamp_min_probability: 0.12
  clamp_max_probability: 0.96999999999999997
  decay_distance_m: 0
  confidence_threshold: 0.55000000000000004
approach: conventional
planner:
  expansions_per_decision: 30
  max_extension_m: 2.5
  min_extension_m: 0.40000000000000002
  density_radius_m: 0.5
  near_radius_m: 2
  crop_margin_m: 0.20000000000000001
  yaw_samples: 16
  min_height_m: 0.5
  max_height_m: 2
  min_value: 25
  crumb_value: -1
  crumb_near_goal_m: 0
  turns_before_route: 1
  stop_gain: own
  max_tree_nodes: 400
  global_sampling: false
  global_expansions_per_decision: 120
  frontier_routing: true
  frontier_route:
    cell_m: 0.23999999999999999
    min_cluster_cells: 4
    min_distance_m: 1
    max_route_m: 150
    reached_radius_m: 1
    abandon_after_drops: 0
    retry_abandoned: false
    validate_legs: true
    max_route_searches: 32
    shift_cells: true
    sight_m: 2
    unknown_run: 3
  traversability:
    safety_margin_m: 0.050000000000000003
    clearing_radius_m: 1
    start_tolerance_m: 0.080000000000000002
  limits:
    max_speed_m_s: 1
    max_acceleration_m_s2: 1
    max_yaw_rate_rad_s: 1.8
    max_yaw_acceleration_rad_s2: 2.5
    min_duration_s: 0.5
  gain:
    set: conventional
    alpha: 1
    beta: 0.22500000000000001
    gamma: 0.20000000000000001
    logit_max: 0.80000000000000004
    max_range_m: 5
    azimuth_step_deg: 10
    elevation_rays: 12
    scx:
      predicted_occupied_weight: 1
      predicted_free_weight: 1
      unknown_weight: 0
      confidence_weighting: false
      occlusion: measured
episode:
  duration_s: 900
  eval_period_s: 10
  early_window_s: 300
snapshot:
  top_down_width_px: 1200
