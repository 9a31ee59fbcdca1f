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
  kSsc,           ///< α·G_unknown + β·G_unmeasured + γ·G_confidence
};
inline constexpr EnumNameTable<GainSet, 2> kGainSetNames = {
    {{GainSet::kConventional, "conventional"}, {GainSet::kSsc, "ssc"}}};
std::string gainSetName(GainSet g);
GainSet parseGainSet(const std::string& name, const std::string& field);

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

  void validate(const std::string& prefix) const;
};

struct GainTerms {
  double unknown = 0, unmeasured = 0, confidence = 0;
  double total(const GainConfig& c) const {
    return c.set == GainSet::kConventional
               ? c.alpha * unknown
               : c.alpha * unknown + c.beta * unmeasured + c.gamma * confidence;
  }
};

/// The gain terms of one voxel as the information view sees it (eqs. 3.11–3.13):
/// unknown = 1 if UNKNOWN in the view; unmeasured = 1 if not measured and predicted FREE;
/// confidence = max(0, logit_max − |L|) if not measured and predicted (observed) at all.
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
  int voxelsSeen() const { return voxels_; }

 private:
  const GainConfig& config_;
  double half_hfov_;
  double bin_rad_;
  std::vector<GainTerms> bins_;
  int voxels_ = 0;
};

}  // namespace foresight
