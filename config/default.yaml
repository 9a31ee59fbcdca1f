# Foresight default configuration. Every key is optional; unknown keys are errors.
# Units are in the key names (SI: metres, seconds, degrees where named _deg).

# Episode seed: sensor noise and every other random draw of a run derive from it.
seed: 1

scene:
  # A scene.yaml (or its folder) to load instead of generating one; empty = generate.
  file: ""
  # Generated house (DESIGN.md §2 scenes/): preset apartment | house | office.
  preset: house
  seed: 1
  size_scale: 1.0                  # footprint scale, [0.7, 1.6]
  min_ceiling_height_m: 2.5
  max_ceiling_height_m: 3.0
  exterior_wall_thickness_m: 0.2
  interior_wall_thickness_m: 0.12
  door_width_m: 0.9                # >= 0.8
  door_height_m: 2.05
  furniture_density: 1.0           # probability scale of optional furniture, [0, 2]
  small_objects_per_surface: 1.5   # mean objects on a 0.4 m^2 table or shelf board
  start_clearance_m: 0.5
  min_start_height_m: 1.0
  max_start_height_m: 1.5

ground_truth:
  voxel_size_m: 0.08               # the global map grid (DESIGN.md §3)

camera:                            # thesis Table 4.1
  width: 640
  height: 480
  hfov_deg: 90
  rate_hz: 10
  max_depth_m: 10                  # returns beyond are invalid; mapping uses 5 m
  num_threads: 2
  mount_position_m: [0.3, 0.0, 0.0]  # in the body frame
  mount_rpy_deg: [0.0, 0.0, 0.0]     # viewing direction relative to body x
  noise:
    enabled: true
    sigma_a_m: 0.0012              # sigma(z) = a + b (z - z0)^2 (Nguyen et al. 2012)
    sigma_b_per_m: 0.0019
    sigma_z0_m: 0.4
    dropout_start_deg: 70          # incidence where dropout begins
    dropout_full_deg: 88           # incidence where every pixel drops

simulator:                         # DESIGN.md §4; vehicle after RotorS' Firefly, 1.5 kg
  physics_dt_s: 0.002              # one fixed Bullet step
  collision_policy: stop           # stop | continue
  collision_debounce_s: 0.5        # re-contacts within this time are the same collision
  vehicle:
    mass_kg: 1.5
    inertia_kgm2: [0.035, 0.035, 0.065]
    arm_length_m: 0.215
    thrust_coefficient: 8.54858e-06    # N / (rad/s)^2
    torque_coefficient: 1.3678e-07     # N m / (rad/s)^2
    max_rotor_speed_rad_s: 995         # thrust-to-weight 2.3
    min_rotor_speed_rad_s: 0
    motor_time_constant_up_s: 0.0125
    motor_time_constant_down_s: 0.025
    rotor_drag_coefficient: 8.06428e-05
    collision_radius_m: 0.1            # the thesis's collision radius
  controller:                      # Lee et al. 2010; gains per unit mass / inertia
    position_gain: [6, 6, 6]
    velocity_gain: [4.7, 4.7, 4.7]
    attitude_gain: [144, 144, 16]
    angular_rate_gain: [19.2, 19.2, 6.4]
    max_position_error_m: 1.0
    max_tilt_deg: 50
    min_vertical_accel_g: 0.3
    max_desired_rate_rad_s: 4.0
    drag_feedforward: true

mapping:                           # the measured map (DESIGN.md §5); voxel = ground_truth.voxel_size_m
  truncation_m: 0.32               # 4 voxels (thesis Table 4.2)
  min_weight: 0.0001               # below: unobserved
  occupied_distance_m: 0           # <= 0: one voxel; the planner's rule (the safe side)
  scoring_occupied_distance_m: 0   # <= 0: 3/8 voxel; the rule maps are scored with, as the
                                   #   ground truth marks only cubes a surface passes through
  hit_occupancy: false             # the planner's rule also marks OCCUPIED every voxel a measured
                                   #   point fell in: a top thinner than a voxel seen from its own
                                   #   height is carved free otherwise (session 24)
  integrator:
    min_range_m: 0.1
    max_range_m: 5.0               # planar depth used for mapping
    carve_beyond_max_range: true   # deeper returns clear free space up to max_range_m
    weighting: inverse_square      # constant | inverse_square
    behind_surface_m: 0.24         # no update farther behind the measured point along its ray
                                   #   (<= 0: only the truncation, Voxblox; see tsdf_integrator.h)
    weight_dropoff: true
    dropoff_epsilon_m: 0           # <= 0: one voxel
    max_weight: 10000
    normal_projection: true        # point-to-plane distances (see mapping/tsdf_integrator.h)
    surface_point_updates: true
    num_threads: 2

ssc:                               # scene completion (DESIGN.md §9)
  model: none                      # none | palnet | unet2d; none never loads a network
  weights: ""                      # weight file, relative to this file's folder
  num_threads: 2                   # libtorch threads
  rate_hz: 1                       # simulated rate of the network (thesis: ~1 FPS)
  view_min_range_m: 0.1            # predictions are fused only inside the frustum, at
  view_max_range_m: 5.0            #   planar depth [min, max]
  placement:                       # the 4.8 x 2.88 x 4.8 m volume, snapped to the map grid
    forward_offset_m: 0.0          # camera to the volume's near face along the heading
    lateral_offset_m: 0.0          # volume centre right of the camera
    floor_voxels_below: 1          # map voxels below the floor z = 0
  encoder:                         # flipped TSDF (shared/models/ENCODING.md)
    margin_m: 0.24                 # distance truncation of the NYU training data
    min_depth_m: 0.5               # depth range of the sign test
    max_depth_m: 8.0
    sample_offset: 0.5             # sign test at the voxel centre (0: corner, as the reference)
    num_threads: 2
  grid_encoder:                    # UNet2d's input on the 60 x 36 x 60 grid (ssc_grid_encoder.h)
    truncation_m: 0.4              # signed distance to the measured depth, clipped at +-this
    min_depth_m: 0.1               # valid depth range
    max_depth_m: 8.0
    num_threads: 2

fusion:                            # the predicted map (DESIGN.md §5, thesis eqs. 3.6-3.10)
  strategy: weighted               # log_odds | naive | scfusion | weighted | counting
  region: volume                   # volume: every voxel of the SSC volume | view: the frustum only
  p_occupied_const: 0.675          # weighted / counting: constant occupied probability
  p_free_const: 0.45               # weighted / counting: constant free probability
  p_scfusion: 0.51                 # scfusion's constant (Wu et al. 2021)
  clamp_min_probability: 0.12      # log-odds clamps
  clamp_max_probability: 0.97
  decay_distance_m: 0              # > 0: updates scaled by exp(-d / decay), d from the camera
  confidence_threshold: 0.55       # hierarchical2 trusts p >= this or p <= 1 - this (free and
                                   # occupied alike; at most min(1 - clamp_min, clamp_max))

# Planning approach (thesis Table 3.1): conventional | conservative | conservative_plus |
# cautiously_optimistic | optimistic | over_optimistic. All but conventional need ssc.model.
approach: conventional

planner:                           # RRT*-inspired informative planner (DESIGN.md §8)
  expansions_per_decision: 30      # fixed per decision: results never depend on CPU speed
  max_extension_m: 5.0             # longest segment, half-size of the sampling box
  min_extension_m: 0.4
  density_radius_m: 0.5            # no two viewpoints closer
  near_radius_m: 2.0               # best parent and rewiring neighbourhood
  crop_margin_m: 0.2               # cropped segments end this far before an obstacle
  yaw_samples: 16                  # candidate yaws per viewpoint
  min_height_m: 0.5
  max_height_m: 2.0
  min_value: 300.0                 # gain per second below which the vehicle turns, then routes to a
                                   #   frontier or backtracks (25 from session 17, stall_tuning.yaml;
                                   #   300 with the crumbs below since session 23, route_shift.yaml)
  turns_before_route: 1            # quarter turns in place, nothing worth min_value, before a
                                   #   frontier route or backtrack (4: a full turn; 1 since
                                   #   turn_followup / turn_abandon_check, session 21)
  crumb_value: 25                  # no frontier route after the turns: fly a branch worth this
                                   #   before backtracking; < 0: none below min_value
  crumb_near_goal_m: 3             # within this of the goal of the route ended last, a branch worth
                                   #   crumb_value is flown (the frontier it went for); 0: off
  stop_gain: own                   # the value min_value / crumb_value judge: own (the gain set's)
                                   #   | conventional (unknown voxels per second on the same tree)
  max_tree_nodes: 400
  global_sampling: false           # nothing worth flying nearby: sample the whole explored volume
  global_expansions_per_decision: 120  #   while turning in place, keeping that tree (DESIGN.md §8);
                                   #   off: measured slower on large_flat (planner config comment)
  frontier_routing: true           # nothing worth flying after the turns: fly a route through
                                   #   known free space to the best frontier cluster, before
                                   #   backtracking (frontier_route.h); off, the conventional
                                   #   planner reached 0.78 instead of 0.98 on large_flat 101
  frontier_route:
    cell_m: 0.24                   # coarse search grid
    min_cluster_cells: 4           # smaller frontier clusters are ignored
    min_distance_m: 1.0            # clusters nearer than this are ignored
    max_route_m: 150.0             # search radius along the route
    reached_radius_m: 1.0          # a cluster this near an earlier route's goal is not chosen
    abandon_after_drops: 0         # a goal whose route was given up (a leg failed its check when
                                   #   due) this many times counts as reached; 0: never
    retry_abandoned: false         # true: goals given up are tried again once no other
                                   #   frontier is left
    validate_legs: true            # every leg of a route passes the vehicle's own check from
                                   #   the leg's start; a grid step that fails is taken out and
                                   #   the route searched again (frontier_route.h; false until
                                   #   session 22: legs_check.yaml, +1.8 % mean AUC)
    max_route_searches: 32         #   at most this many searches for one route
    shift_cells: true              # a cell whose centre fails the check is tried shifted by 1/5, 2/5
                                   #   of a cell along x or y (doorways between two cell rows)
    sight_m: 2.0                   # a frontier cell sees unknown_run unknown voxels in a row
    unknown_run: 3                 #   within this distance horizontally, before any surface
  traversability:                  # DESIGN.md §6; the same radius for every approach
    safety_margin_m: 0.15          # checked radius = simulator.vehicle.collision_radius_m + this;
                                   #   within this distance of the vehicle the margin ramps in
                                   #   from 0, so a vehicle found inside it can still leave
    clearing_radius_m: 1.0         # unknown counts as free this close to the vehicle; with the
                                   #   camera 0.3 m ahead of the body, 0.2 m never lets it start
    start_tolerance_m: 0.0         # at the vehicle itself the checked radius is the collision
                                   #   radius less this (growing with the distance), so a band
                                   #   voxel found inside the radius does not hold it (session 24)
  limits:                          # thesis Table 4.3
    max_speed_m_s: 3.0
    max_acceleration_m_s2: 3.0
    max_yaw_rate_rad_s: 2.6
    max_yaw_acceleration_rad_s2: 2.5 # the vehicle's yaw torque at its lowest thrust (not in the
                                   # thesis): faster turns are not flown, the camera lags
    min_duration_s: 0.5
  gain:                            # eqs. 3.11-3.14
    set: conventional              # conventional (alpha only) | ssc (the thesis: all three
                                   # terms) | scx (SC-Explorer: predicted-but-unmeasured space)
    alpha: 1.0
    beta: 0.225
    gamma: 0.2
    logit_max: 0.8
    max_range_m: 5.0
    azimuth_step_deg: 10           # ray grid of the gain (each voxel counted once)
    elevation_rays: 12
    scx:                           # gain set scx (DESIGN.md §8): per visible unmeasured voxel
      predicted_occupied_weight: 1.0
      predicted_free_weight: 1.0
      unknown_weight: 0.0          # neither measured nor predicted
      confidence_weighting: false  # true: predicted weights scaled by 2|p - 1/2|
      occlusion: measured          # measured: rays stop at measured OCCUPIED only | information

episode:
  duration_s: 900                  # simulated (the thesis's 15 minutes)
  eval_period_s: 30                # metrics against ground truth every this often
  early_window_s: 300              # the coverage curve's area also over the first this long

snapshot:
  top_down_width_px: 1200
