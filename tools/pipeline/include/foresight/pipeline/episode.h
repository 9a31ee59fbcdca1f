#pragma once
/// One closed-loop exploration episode (DESIGN.md §1, §11): physics, camera, measured map,
/// scene completion and fusion, planner decisions and evaluation, all on the simulated clock.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "foresight/mapping/map_metrics.h"
#include "foresight/pipeline/config.h"
#include "foresight/planning/informative_planner.h"
#include "foresight/sim/simulator.h"

namespace foresight {

/// Metrics of one map or view at one evaluation time.
struct EpisodeSample {
  double time_s = 0;
  /// measured | predicted | traversability | information | completed (the hierarchical view:
  /// the map with completions) | predicted_unmeasured (the predicted
  /// map over the explorable voxels the measured map does not know yet: what a completion
  /// offers ahead of the camera, and how much of it is right)
  std::string map;
  MapMetrics metrics;
};

struct TrajectorySample {
  double time_s = 0;
  Vec3d position_W = Vec3d::Zero(), velocity_W = Vec3d::Zero();
  double yaw_rad = 0;
  /// The reference the controller was tracking at this time (the planner's segment).
  Vec3d ref_position_W = Vec3d::Zero();
  double ref_yaw_rad = 0;
};

/// How closely the vehicle flew its references, over the camera frames (summary.json
/// "tracking"): the camera looks along the vehicle's yaw, the planner scored the reference's.
struct TrackingStatistics {
  double yaw_error_deg_p50 = 0, yaw_error_deg_p95 = 0, yaw_error_deg_max = 0;
  double position_error_m_p50 = 0, position_error_m_p95 = 0, position_error_m_max = 0;
};
TrackingStatistics trackingStatistics(const std::vector<TrajectorySample>& trajectory);

/// One planner decision, for decisions.csv (DESIGN.md §8 instrumentation).
struct DecisionSample {
  double time_s = 0;
  PlannerDecision::Kind kind = PlannerDecision::Kind::kDone;
  double value = 0;
  double completion_share = 0;  ///< NaN where the decision had no predicted map
  PlannerDecision::Counterfactual conventional = PlannerDecision::Counterfactual::kNone;
  int tree_nodes = 0;
};

/// Wall-clock seconds per component (not part of the deterministic record).
struct EpisodeTiming {
  double render = 0, tsdf = 0, ssc = 0, fusion = 0, planning = 0, evaluation = 0, physics = 0,
         total = 0;
};

struct EpisodeResult {
  std::string outcome;  ///< completed | collision
  double sim_time_s = 0, path_length_m = 0;
  int decisions = 0, explore_decisions = 0, rotations = 0, backtracks = 0, routes = 0, ssc_runs = 0;
  /// Non-finite states the simulator met and handled (STYLE.md habit 19).
  int numerical_warnings = 0;
  std::vector<EpisodeSample> samples;
  std::vector<TrajectorySample> trajectory;
  std::vector<CollisionEvent> collisions;
  std::vector<DecisionSample> decision_log;
  EpisodeTiming timing;
  /// The measured coverage at each evaluation time.
  std::vector<std::pair<double, double>> coverage;
};

class Episode {
 public:
  /// Builds the scene, ground truth, simulator, camera, maps, predictor (only if the approach or
  /// gain set needs one) and planner. Throws std::invalid_argument for bad input.
  explicit Episode(const ForesightConfig& config);
  ~Episode();

  /// Runs to the configured duration or the first collision (policy stop). `progress` gets a
  /// line at every evaluation.
  EpisodeResult run(const std::function<void(const std::string&)>& progress = {});

  /// Writes the record of DESIGN.md §11 into `dir`: config.yaml, summary.json, metrics.csv,
  /// trajectory.csv, collisions.csv, timing.json, the final maps and the snapshots. Record
  /// files of an earlier run in `dir` are removed first (summary.json first of all), so the
  /// folder never mixes two runs; other files are kept.
  /// `maps` false leaves out the final maps and the replay voxels (measured_map.fsmap,
  /// measured_surface.ply, predicted_map.ply, replay_voxels.bin: ~250 MB on large_flat, the
  /// rest ~1 MB); the snapshots, the metrics and everything a study keeps are written.
  void writeRecord(const std::filesystem::path& dir, const EpisodeResult& result,
                   bool maps = true) const;

  const ForesightConfig& config() const { return config_; }
  /// Explorable volume of the scene's ground truth (free + occupied), m³: what costs that grow
  /// with the house are divided by in `bench episode`.
  double explorableVolumeM3() const;

 private:
  struct State;
  ForesightConfig config_;
  std::unique_ptr<State> s_;
};

/// The names of the files a record may hold (writeRecord writes a subset: the predicted map
/// and its snapshot only with a predictor). The folder may hold others (a sweep's episode.yaml
/// and log.txt), which are never touched.
const std::vector<std::string>& recordFileNames();

/// Checks, before an episode runs, that `dir` can take its record: `dir` is a folder or can be
/// created as one, a file can be written in it, and it holds no record file of an earlier run
/// unless `replace` (then writeRecord removes the old run's files, so none stays stale).
/// Throws std::invalid_argument naming `option` and `dir`. Creates `dir` if it is missing.
void prepareRecordFolder(const std::filesystem::path& dir, bool replace, const std::string& option);

/// summary.json's content (deterministic: no wall-clock figures).
std::string episodeSummaryJson(const ForesightConfig& config, const EpisodeResult& r,
                               const std::string& scene_name);

}  // namespace foresight
