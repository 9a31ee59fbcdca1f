#include "foresight/planning/gain.h"

#include <cmath>
#include <unordered_set>

#include "foresight/common/check.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/mapping/tsdf_integrator.h"

namespace foresight {

std::string gainSetName(GainSet g) { return g == GainSet::kConventional ? "conventional" : "ssc"; }

GainSet parseGainSet(const std::string& name, const std::string& field) {
  if (name == "conventional") return GainSet::kConventional;
  if (name == "ssc") return GainSet::kSsc;
  throwInvalid(field, "got '" + name + "', allowed: conventional, ssc");
}

void GainConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".alpha", alpha, 0.0, 100.0);
  requireInRange(prefix + ".beta", beta, 0.0, 100.0);
  requireInRange(prefix + ".gamma", gamma, 0.0, 100.0);
  requireInRange(prefix + ".logit_max", logit_max, 0.0, 20.0);
  requireInRange(prefix + ".max_range_m", max_range_m, 0.2, 50.0);
  requireInRange(prefix + ".azimuth_step_deg", azimuth_step_deg, 0.5, 90.0);
  requireInRange(prefix + ".elevation_rays", elevation_rays, 1, 200);
}

namespace {

// The terms of a voxel whose information-view state the caller already has.
GainTerms voxelGainGiven(const PlanningMaps& maps, const Vec3i& voxel, VoxelState info,
                         const GainConfig& config) {
  GainTerms g;
  if (info == VoxelState::kUnknown) g.unknown = 1;
  if (maps.predicted && maps.measured->state(voxel) == VoxelState::kUnknown &&
      maps.predicted->observed(voxel)) {
    if (maps.predicted->state(voxel) == VoxelState::kFree) g.unmeasured = 1;
    g.confidence = std::max(0.0, config.logit_max - std::abs(double(maps.predicted->logOdds(voxel))));
  }
  return g;
}

}  // namespace

GainTerms voxelGain(const PlanningMaps& maps, const Vec3i& voxel, const GainConfig& config) {
  return voxelGainGiven(maps, voxel, maps.information->state(voxel), config);
}

ViewpointGain::ViewpointGain(const PlanningMaps& maps, const Vec3d& camera_W,
                             const CameraIntrinsics& K, const GainConfig& config)
    : config_(config),
      half_hfov_(std::atan(0.5 * K.width / K.fx)),
      bin_rad_(config.azimuth_step_deg * M_PI / 180.0) {
  const int bins = std::max(1, int(std::lround(2 * M_PI / bin_rad_)));
  bin_rad_ = 2 * M_PI / bins;
  bins_.assign(size_t(bins), GainTerms{});
  const double half_vfov = std::atan(0.5 * K.height / K.fy);
  const double v = maps.measured->config().voxel_size_m;
  std::unordered_set<Vec3i, BlockIndexHash> seen;
  for (int b = 0; b < bins; ++b) {
    const double az = (b + 0.5) * bin_rad_;
    for (int e = 0; e < config.elevation_rays; ++e) {
      const double el = -half_vfov + (e + 0.5) * (2 * half_vfov / config.elevation_rays);
      const Vec3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      GainTerms& bin = bins_[size_t(b)];
      traverseCells(camera_W, camera_W + dir * config.max_range_m, v, [&](const Vec3i& c) {
        const VoxelState info = maps.information->state(c);
        if (seen.insert(c).second) {
          const GainTerms g = voxelGainGiven(maps, c, info, config);
          bin.unknown += g.unknown;
          bin.unmeasured += g.unmeasured;
          bin.confidence += g.confidence;
          ++voxels_;
        }
        return info != VoxelState::kOccupied;  // rays stop at OCCUPIED
      });
    }
  }
}

GainTerms ViewpointGain::at(double yaw) const {
  GainTerms sum;
  const int n = int(bins_.size());
  for (int b = 0; b < n; ++b) {
    const double az = (b + 0.5) * bin_rad_;
    if (std::abs(std::remainder(az - yaw, 2 * M_PI)) > half_hfov_) continue;
    sum.unknown += bins_[size_t(b)].unknown;
    sum.unmeasured += bins_[size_t(b)].unmeasured;
    sum.confidence += bins_[size_t(b)].confidence;
  }
  return sum;
}

double ViewpointGain::bestYaw(int samples, GainTerms* best) const {
  double best_yaw = 0, best_total = -1;
  for (int k = 0; k < samples; ++k) {
    const double yaw = std::remainder(2 * M_PI * k / samples, 2 * M_PI);
    const GainTerms g = at(yaw);
    if (g.total(config_) > best_total) {
      best_total = g.total(config_);
      best_yaw = yaw;
      *best = g;
    }
  }
  return best_yaw;
}

}  // namespace foresight
