#pragma once
/// `foresight fusion-study` (thesis §5.2): a vehicle flies a scripted tour through a house; every
/// camera frame goes into the measured map, the SSC model runs at its rate, and each completion
/// is fused into one predicted map per strategy. Metrics of every strategy and view over time.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "foresight/mapping/map_metrics.h"
#include "foresight/mapping/map_views.h"
#include "foresight/pipeline/config.h"
#include "foresight/studies/scripted_tour.h"

namespace foresight {

struct FusionStudySpec {
  /// Scene, camera, mapping, ssc (a model is required) and fusion constants; config.seed seeds
  /// the depth noise. The collision policy is forced to `continue` (collisions are reported).
  ForesightConfig config;
  std::vector<FusionStrategyKind> strategies = allFusionStrategies();
  ScriptedTourConfig tour;
  /// Simulated time between metric samples.
  double sample_period_s = 10.0;
  /// > 0: stop the tour after this long.
  double max_duration_s = 0.0;
};

/// One metrics sample of one map view; `strategy` is "-" for the measured map.
struct FusionStudyRow {
  double time_s = 0;
  std::string strategy, view;
  MapMetrics all;                 ///< over every explorable voxel
  MapMetrics excluding_measured;  ///< over explorable voxels the measured map has not observed
};

struct FusionStudySummary {
  double duration_s = 0, path_length_m = 0;
  int frames = 0, ssc_runs = 0, collisions = 0;
  std::vector<std::string> visited_rooms, skipped_rooms;
  std::vector<FusionStudyRow> rows;  ///< every sample, every map and view
  double wall_s = 0;
};

/// Runs the study and writes into `out`: config.yaml, metrics.csv, summary.md, metrics.png,
/// and the top-down snapshots ground_truth.png, measured.png and predicted_<strategy>.png (with
/// the flown path). `progress` gets a line per sample.
FusionStudySummary runFusionStudy(const FusionStudySpec& spec, const std::filesystem::path& out,
                                  const std::function<void(const std::string&)>& progress);

/// The final sample of each map and view as a Markdown table.
std::string formatFusionStudyTable(const FusionStudySummary& s);

}  // namespace foresight
