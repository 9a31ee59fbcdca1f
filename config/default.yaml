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

snapshot:
  top_down_width_px: 1200
