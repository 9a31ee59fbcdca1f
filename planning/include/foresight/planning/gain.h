#pragma once
/// Information gain of a viewpoint (DESIGN.md §8, thesis eqs. 3.11–3.14), cast through the
/// approach's information view with a downsampled camera model.
#include <string>
#include <vector>

#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/enum_names.h"
#include "foresight/planning/planning_maps.h"

namespace foresight {

enum class GainSet {
  kConventional,  ///< α·G_unknown only
  kSsc,           ///< α·G_unknown + β·G_unmeasured + γ·G_confidence (the thesis)
  kScx,           ///< SC-Explorer's: predicted-but-unmeasured space, weighted by its state
};
inline constexpr EnumNameTable<GainSet, 3> kGainSetNames = {
    {{GainSet::kConventional, "conventional"}, {GainSet::kSsc, "ssc"}, {GainSet::kScx, "scx"}}};
std::string gainSetName(GainSet g);
GainSet parseGainSet(const std::string& name, const std::string& field);

/// What stops a gain ray: OCCUPIED in the approach's information view (the thesis's gains), or
/// OCCUPIED in the measured map only (SC-Explorer: a predicted wall does not hide what lies
/// behind it).
enum class GainOcclusion { kInformation, kMeasured };
inline constexpr EnumNameTable<GainOcclusion, 2> kGainOcclusionNames = {
    {{GainOcclusion::kInformation, "information"}, {GainOcclusion::kMeasured, "measured"}}};

/// The `scx` gain set (DESIGN.md §8; Schmid et al. 2022, ssc_exploration_evaluator): each visible
/// voxel the measured map does not know scores its weight by the predicted map's state.
struct ScxGainConfig {
  double predicted_occupied_weight = 1.0;
  double predicted_free_weight = 1.0;
  /// Neither measured nor predicted.
  double unknown_weight = 0.0;
  /// Scale a predicted voxel's weight by 2|p − ½|, p = σ(L).
  bool confidence_weighting = false;
  GainOcclusion occlusion = GainOcclusion::kMeasured;

  void validate(const std::string& prefix) const;
};

struct GainConfig {
  GainSet set = GainSet::kConventional;
  double alpha = 1.0;
  double beta = 0.225;
  double gamma = 0.2;
  /// G_confidence = max(0, logit(max) − |L|) with logit(max) = 0.8 (the thesis's value).
  double logit_max = 0.8;
  double max_range_m = 5.0;
  /// Ray grid: azimuth step over the full circle and rows over the camera's vertical FOV. Each
  /// voxel is counted once per viewpoint, in the azimuth bin of the first ray that reaches it;
  /// a yaw's gain sums the bins inside the camera's horizontal FOV.
  double azimuth_step_deg = 10.0;
  int elevation_rays = 12;
  ScxGainConfig scx;

  /// Rays stop at OCCUPIED in the measured map (scx with occlusion `measured`) rather than in
  /// the information view.
  bool occludedByMeasured() const {
    return set == GainSet::kScx && scx.occlusion == GainOcclusion::kMeasured;
  }
  void validate(const std::string& prefix) const;
};

struct GainTerms {
  /// The thesis's terms (eqs. 3.11–3.13).
  double unknown = 0, unmeasured = 0, confidence = 0;
  /// scx: not measured and predicted occupied / free (each weighted by 2|p − ½| under
  /// confidence weighting), and neither measured nor predicted.
  double predicted_occupied = 0, predicted_free = 0, unpredicted = 0;
  /// The conventional gain's count (UNKNOWN in the measured map, rays stopped by the measured
  /// map), kept beside the approach's terms so a decision can be compared with what the
  /// conventional planner would choose on the same tree. Filled only where a predicted map
  /// exists; it is not part of total() for any set but `conventional`, where it equals `unknown`.
  double conventional = 0;

  double total(const GainConfig& c) const {
    switch (c.set) {
      case GainSet::kConventional: return c.alpha * unknown;
      case GainSet::kSsc: return c.alpha * unknown + c.beta * unmeasured + c.gamma * confidence;
      case GainSet::kScx:
        return c.scx.predicted_occupied_weight * predicted_occupied +
               c.scx.predicted_free_weight * predicted_free + c.scx.unknown_weight * unpredicted;
    }
    return 0;
  }
  /// The part of total() that exists only because of the predicted map: β·G_unmeasured +
  /// γ·G_confidence (ssc), the predicted terms (scx), 0 (conventional).
  double completionPart(const GainConfig& c) const {
    switch (c.set) {
      case GainSet::kConventional: return 0;
      case GainSet::kSsc: return c.beta * unmeasured + c.gamma * confidence;
      case GainSet::kScx:
        return c.scx.predicted_occupied_weight * predicted_occupied +
               c.scx.predicted_free_weight * predicted_free;
    }
    return 0;
  }
  GainTerms& operator+=(const GainTerms& o) {
    unknown += o.unknown;
    unmeasured += o.unmeasured;
    confidence += o.confidence;
    predicted_occupied += o.predicted_occupied;
    predicted_free += o.predicted_free;
    unpredicted += o.unpredicted;
    conventional += o.conventional;
    return *this;
  }
};

/// The gain terms of one voxel as the maps see it (eqs. 3.11–3.13 and scx): unknown = 1 if
/// UNKNOWN in the information view; unmeasured = 1 if not measured and predicted FREE;
/// confidence = max(0, logit_max − |L|) if not measured and predicted (observed) at all;
/// predicted_occupied / predicted_free / unpredicted as in GainTerms; conventional = 1 if not
/// measured.
GainTerms voxelGain(const PlanningMaps& maps, const Vec3i& voxel, const GainConfig& config);

/// Per-azimuth-bin gains of a viewpoint, for choosing its yaw.
class ViewpointGain {
 public:
  /// Casts the ray grid from the camera position `camera_W` (the body position plus the mount
  /// offset is ignored: the mount is 0.3 m forward, less than a map voxel per metre of range).
  ViewpointGain(const PlanningMaps& maps, const Vec3d& camera_W, const CameraIntrinsics& K,
                const GainConfig& config);
  /// Gain of looking along `yaw` (camera horizontal FOV centred on it).
  GainTerms at(double yaw) const;
  /// The best of `samples` evenly spaced yaws (first on ties), and its gain.
  double bestYaw(int samples, GainTerms* best) const;
  /// The largest conventional count over the same yaws (the conventional gain's own yaw choice).
  double bestConventional(int samples) const;
  int voxelsSeen() const { return voxels_; }

 private:
  const GainConfig& config_;
  double half_hfov_;
  double bin_rad_;
  std::vector<GainTerms> bins_;
  int voxels_ = 0;
};

}  // namespace foresight
