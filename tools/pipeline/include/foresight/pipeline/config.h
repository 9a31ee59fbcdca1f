#pragma once
/// The effective configuration of a Foresight run: one struct per module, read from YAML in one
/// place (this file's .cc, through one field list per struct that both reads and writes), and
/// written back into every record. The YAML nesting is the struct nesting.
#include <cstdint>
#include <filesystem>
#include <string>

#include "foresight/inference/ssc_predictor.h"
#include "foresight/mapping/map_views.h"
#include "foresight/mapping/predicted_map.h"
#include "foresight/planning/informative_planner.h"
#include "foresight/mapping/tsdf_integrator.h"
#include "foresight/scenes/ground_truth.h"
#include "foresight/scenes/house_generator.h"
#include "foresight/sim/rgbd_camera.h"
#include "foresight/sim/simulator.h"

namespace foresight {

struct SceneSourceConfig {
  /// A scene folder's scene.yaml (or any scene.yaml path); empty = generate one.
  std::string file;
  /// The generator's fields sit directly in the `scene` mapping (scene.preset, scene.size_scale)
  /// and validate with the prefix "scene".
  HouseGeneratorConfig generator;
  uint64_t seed = 1;
};

/// The measured map (DESIGN.md §5). Its voxel size is the grid's, `ground_truth.voxel_size_m`.
struct MappingConfig {
  double truncation_m = 0.32;
  double min_weight = 1e-4;
  double occupied_distance_m = 0.0;  ///< <= 0: one voxel; the planner's rule
  double scoring_occupied_distance_m = 0.0;  ///< <= 0: 3/8 voxel; the rule metrics use
  bool hit_occupancy = false;  ///< the planner's rule also reads hits (TsdfMapConfig)
  TsdfIntegratorConfig integrator;

  TsdfMapConfig mapConfig(double voxel_size_m) const {
    TsdfMapConfig m;
    m.voxel_size_m = voxel_size_m;
    m.truncation_m = truncation_m;
    m.min_weight = min_weight;
    m.occupied_distance_m = occupied_distance_m;
    m.scoring_occupied_distance_m = scoring_occupied_distance_m;
    m.hit_occupancy = hit_occupancy;
    return m;
  }
};

/// Scene completion (DESIGN.md §9): the network, how often it runs, and its input encoding.
struct SscConfig {
  /// model none | palnet | unet2d ("none", the default: the conventional approach, no network
  /// is ever loaded). A relative weight path is resolved against the config file's folder by
  /// loadConfig. Its fields sit directly in the `ssc` mapping (ssc.model, ssc.weights).
  SceneCompletionModelConfig network;
  /// Simulated rate of the SSC model (the thesis's ~1 FPS network).
  double rate_hz = 1.0;
  /// Also directly in the `ssc` mapping (ssc.view_max_range_m, ssc.placement, ...).
  SscPredictorConfig predictor;

  void validate(const std::string& prefix) const;
};

/// One exploration episode (DESIGN.md §1, §11).
struct EpisodeConfig {
  double duration_s = 900.0;     ///< simulated; the thesis's 15 minutes
  double eval_period_s = 30.0;   ///< simulated time between metric samples
  /// The coverage curve's area is also reported over the first this many seconds: exploration
  /// speed is read before the house saturates.
  double early_window_s = 300.0;
  void validate(const std::string& prefix) const;
};

struct SnapshotConfig {
  int top_down_width_px = 1200;
  void validate(const std::string& prefix) const;
};

struct ForesightConfig {
  /// Episode seed: noise and every other random draw of a run derive from it.
  uint64_t seed = 1;
  SceneSourceConfig scene;
  GroundTruthConfig ground_truth;
  RgbdCameraConfig camera;
  SimulatorConfig simulator;
  MappingConfig mapping;
  SscConfig ssc;
  /// The predicted map's fusion (DESIGN.md §5).
  FusionConfig fusion;
  /// Planning approach (thesis Table 3.1): which map view each planning stage uses.
  std::string approach = "conventional";
  /// The planner; its traversability radius is the vehicle's collision radius
  /// (simulator.vehicle.collision_radius_m) for every approach.
  PlannerConfig planner;
  EpisodeConfig episode;
  SnapshotConfig snapshot;

  /// The planner config with the vehicle radius filled in from the simulator.
  /// The approach or the gain set reads the predicted map (and so needs a scene-completion
  /// model): every approach but conventional, and every gain set but conventional.
  bool needsPrediction() const;
  PlannerConfig effectivePlanner() const {
    PlannerConfig p = planner;
    p.traversability.vehicle_radius_m = simulator.vehicle.collision_radius_m;
    return p;
  }

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// Parses YAML text; `source` names the file in error messages. Unknown keys, wrong types and
/// out-of-range values throw std::invalid_argument("<source>: <field>: <what>").
ForesightConfig parseConfig(const std::string& yaml_text, const std::string& source);
/// Parses the config.yaml an episode record keeps. A key the record lacks (written before the
/// key existed) takes the value it was introduced at, which kept the behaviour from before it,
/// even where its default has changed since (planner.turns_before_route: 4); other keys as
/// parseConfig.
ForesightConfig parseRecordedConfig(const std::string& yaml_text, const std::string& source);
/// Reads and parses a file.
ForesightConfig loadConfig(const std::filesystem::path& path);
/// The effective config as YAML that parseConfig reads back to the same values.
std::string configToYaml(const ForesightConfig& config);

/// The scene a config names: its file if set, else the house generated from preset and seed.
Scene resolveScene(const SceneSourceConfig& source);

}  // namespace foresight
