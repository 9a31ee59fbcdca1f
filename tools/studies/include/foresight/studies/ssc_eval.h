#pragma once
/// `foresight eval-ssc`: scene-completion networks scored against ground truth on frames from
/// seeded viewpoints in generated houses (thesis §4.4.1, DESIGN.md §7).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "foresight/inference/ssc_evaluation.h"
#include "foresight/studies/camera_paths.h"
#include "foresight/pipeline/config.h"

namespace foresight {

struct SscEvalSpec {
  /// Scene generator, camera (with its noise), grid and SSC encoder settings; config.seed seeds
  /// the depth noise.
  ForesightConfig config;
  /// One generated house per seed (config.scene.generator's preset).
  std::vector<uint64_t> scene_seeds;
  int frames_per_scene = 4;
  uint64_t pose_seed = 1;
  ViewpointSamplerConfig viewpoints;
  /// Volume placements to compare (ssc.placement.forward_offset_m values); empty = the config's.
  std::vector<double> forward_offsets;
};

struct SscEvalModel {
  std::string label;  ///< column name, e.g. "palnet"
  SceneCompletionModelConfig config;
};

/// Where in the volume a prediction is scored (voxels with a known label only):
/// - evaluated: the thesis's voxels, occluded or surface voxels in view (SscCoarseMasks::nonempty);
/// - out_of_view: voxels whose centre does not project into the image within the predictor's
///   view ranges (coarseViewMask == 0) — what whole-volume fusion (fusion.region: volume) adds
///   to the map and the camera has not seen;
/// - volume: every voxel.
enum class SscEvalRegion { kEvaluated, kOutOfView, kVolume };
constexpr int kNumSscEvalRegions = 3;
const char* sscEvalRegionName(SscEvalRegion r);

/// One (model, placement, frame, region) evaluation.
struct SscFrameResult {
  std::string model;
  double forward_offset_m = 0;
  SscEvalRegion region = SscEvalRegion::kEvaluated;
  uint64_t scene_seed = 0;
  int frame = 0;
  SscConfusion confusion;
  SscScores scores;
  double encode_ms = 0, forward_ms = 0;
};

/// Confusions summed over all frames of one (model, placement, region), plus per-frame means.
struct SscEvalTotal {
  std::string model;
  double forward_offset_m = 0;
  SscEvalRegion region = SscEvalRegion::kEvaluated;
  int frames = 0;
  SscConfusion confusion;
  SscScores scores;                 ///< of the summed confusion
  double mean_frame_sc_iou = 0;     ///< mean over frames (frames with a NaN are skipped)
  double mean_frame_miou = 0;
  /// Per-frame timings: the median over the frames after the first (the first call of a
  /// network allocates: ~540 ms for UNet2d against ~10 ms after). With one frame, that frame.
  double median_encode_ms = 0, median_forward_ms = 0;
};

/// The median of `ms` without its first element (the warm-up call); NaN if `ms` is empty, the
/// one value if it has one.
double warmMedianMs(std::vector<double> ms);

struct SscEvalResult {
  std::vector<SscFrameResult> frames;
  std::vector<SscEvalTotal> totals;
};

/// Runs every model on every frame and placement, scoring every region. `progress` receives one
/// line per frame and model (the evaluated region's scores).
/// Throws std::invalid_argument for a bad spec or model file.
SscEvalResult runSscEvaluation(const SscEvalSpec& spec, const std::vector<SscEvalModel>& models,
                               const std::function<void(const std::string&)>& progress);

/// Writes `frames.csv` (one row per frame result) and `summary.csv` (one row per total, with
/// per-class IoU) into `dir`, atomically.
void writeSscEvalCsv(const std::filesystem::path& dir, const SscEvalResult& result);

/// A Markdown table of the totals (SC P/R/IoU, mIoU, per-frame means, ms per frame).
std::string formatSscEvalTable(const SscEvalResult& result);

}  // namespace foresight
