#pragma once
/// A record's replay (`foresight view`, `explore --view`): a self-contained page that opens from
/// file:// with no server and no network — three.js from Debian's libjs-three copied beside it,
/// the data in one script of base64 typed arrays — showing the scene, the measured and predicted
/// maps, the flown path with a time slider, the camera frustum, collisions and the metric
/// curves. Map growth needs no map per step: the episode keeps, per voxel, the simulated time it
/// was first observed (measured) and first predicted (ObservationTimes), written with the record
/// as replay_voxels.bin beside the final voxels' states.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "foresight/common/voxel_grid.h"
#include "foresight/mapping/predicted_map.h"
#include "foresight/mapping/tsdf_map.h"

namespace foresight {

/// First-observed and first-predicted times of the voxels of one box (the ground truth's).
class ObservationTimes {
 public:
  explicit ObservationTimes(const VoxelBox& box);

  /// Stamps `t` on every voxel of the box that `measured` has observed (weight ≥ its minimum)
  /// or `predicted` has fused, and that had no time of that kind yet. Follows the maps'
  /// changes (BlockLayer ticks): call it with the same two maps every time.
  void update(double t, const TsdfMap& measured, const PredictedMap* predicted);

  const VoxelBox& box() const { return box_; }
  /// +inf where never observed / predicted (or outside the box).
  float measuredTime(const Vec3i& voxel) const;
  float predictedTime(const Vec3i& voxel) const;

 private:
  VoxelBox box_;
  std::vector<float> measured_, predicted_;
  uint64_t measured_tick_ = 0, predicted_tick_ = 0;  // first tick not yet visited
};

/// The final maps' voxels a replay draws, each with its first time.
struct ReplayVoxels {
  double voxel_size_m = 0;
  struct Measured {
    Vec3i voxel;
    float time_s;  ///< first observed
  };
  struct Predicted {
    Vec3i voxel;
    float time_s;  ///< first predicted
    float log_odds;
    uint8_t label;
  };
  std::vector<Measured> measured;    ///< occupied under the scoring rule, in the box
  std::vector<Predicted> predicted;  ///< predicted occupied (log-odds > 0), in the box
};

/// Collects the voxels (a voxel without a time is stamped `end_s`).
ReplayVoxels collectReplayVoxels(const TsdfMap& measured, const PredictedMap* predicted,
                                 const ObservationTimes& times, double end_s);
/// replay_voxels.bin: "FSRV", version 1, voxel size, counts, then the voxels (little-endian).
std::string serializeReplayVoxels(const ReplayVoxels& v);
/// Throws std::invalid_argument naming `file` for anything that is not such a file.
ReplayVoxels parseReplayVoxels(const std::string& bytes, const std::string& file);

struct ReplayViewSummary {
  std::filesystem::path index_html;
  size_t path_points = 0, measured_voxels = 0, predicted_voxels = 0, scene_triangles = 0;
  size_t data_bytes = 0;
};

/// Writes `out_dir`/index.html, three.min.js and replay_data.js from the record in `record_dir`
/// (config.yaml, trajectory.csv, metrics.csv, collisions.csv, replay_voxels.bin; the scene is
/// rebuilt from the config). Throws std::invalid_argument naming the file that is missing or
/// malformed (a record made before replays existed has no replay_voxels.bin).
ReplayViewSummary writeReplayView(const std::filesystem::path& record_dir,
                                  const std::filesystem::path& out_dir);

/// Where three.min.js is read from: FORESIGHT_THREE_JS, else Debian's libjs-three.
std::filesystem::path threeJsPath();
/// Throws std::invalid_argument naming the file if three.js (or its OrbitControls) is missing.
void threeJsOrThrow();

}  // namespace foresight
