#include "foresight/planning/gain.h"

#include <cmath>
#include <vector>

#include "foresight/common/check.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/mapping/voxel_ray.h"

namespace foresight {

std::string gainSetName(GainSet g) { return std::string(enumName(kGainSetNames, g)); }

GainSet parseGainSet(const std::string& name, const std::string& field) {
  const auto g = parseEnumName(kGainSetNames, name);
  if (!g) throwInvalid(field, "got '" + name + "', allowed: " + enumNameList(kGainSetNames));
  return *g;
}

void GainConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".alpha", alpha, 0.0, 100.0);
  requireInRange(prefix + ".beta", beta, 0.0, 100.0);
  requireInRange(prefix + ".gamma", gamma, 0.0, 100.0);
  requireInRange(prefix + ".logit_max", logit_max, 0.0, 20.0);
  requireInRange(prefix + ".max_range_m", max_range_m, 0.2, 50.0);
  requireInRange(prefix + ".azimuth_step_deg", azimuth_step_deg, 0.5, 90.0);
  requireInRange(prefix + ".elevation_rays", elevation_rays, 1, 200);
  scx.validate(prefix + ".scx");
}

void ScxGainConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".predicted_occupied_weight", predicted_occupied_weight, 0.0, 100.0);
  requireInRange(prefix + ".predicted_free_weight", predicted_free_weight, 0.0, 100.0);
  requireInRange(prefix + ".unknown_weight", unknown_weight, 0.0, 100.0);
}

namespace {

// The terms of a voxel given its information-view state, whether the measured map knows it,
// and its predicted-map entry (null: none). `conventional` is left to the caller (it is counted
// along rays stopped by the measured map).
GainTerms voxelGainGiven(VoxelState info, bool measured_unknown, const PredictedVoxel* predicted,
                         const GainConfig& config) {
  GainTerms g;
  if (info == VoxelState::kUnknown) g.unknown = 1;
  if (!measured_unknown) return g;
  if (predicted && predicted->observed) {
    const bool occupied = PredictedMap::stateOf(*predicted) == VoxelState::kOccupied;
    if (!occupied) g.unmeasured = 1;
    g.confidence = std::max(0.0, config.logit_max - std::abs(double(predicted->log_odds)));
    const double w = config.scx.confidence_weighting
                         ? 2.0 * std::abs(sigmoid(double(predicted->log_odds)) - 0.5)
                         : 1.0;
    (occupied ? g.predicted_occupied : g.predicted_free) = w;
  } else {
    g.unpredicted = 1;
  }
  return g;
}

// The cells the ray grid can reach from one viewpoint, one bit each: which were counted.
class SeenCells {
 public:
  SeenCells(const Vec3i& lo, const Vec3i& hi)
      : lo_(lo), size_(hi - lo + Vec3i::Ones()),
        bits_((size_t(size_.x()) * size_t(size_.y()) * size_t(size_.z()) + 63) / 64, 0) {}
  /// Marks the cell; true if it was not marked before.
  bool insert(const Vec3i& c) {
    const Vec3i r = c - lo_;
    FORESIGHT_CHECK((r.array() >= 0).all() && (r.array() < size_.array()).all(),
                    "gain ray left its bounding box");
    const size_t i = (size_t(r.z()) * size_t(size_.y()) + size_t(r.y())) * size_t(size_.x()) + size_t(r.x());
    const uint64_t bit = uint64_t(1) << (i % 64);
    const bool fresh = !(bits_[i / 64] & bit);
    bits_[i / 64] |= bit;
    return fresh;
  }

 private:
  Vec3i lo_, size_;
  std::vector<uint64_t> bits_;
};

}  // namespace

GainTerms voxelGain(const PlanningMaps& maps, const Vec3i& voxel, const GainConfig& config) {
  const PredictedVoxel* p = maps.predicted ? maps.predicted->layer().voxel(voxel) : nullptr;
  const bool measured_unknown = maps.measured->state(voxel) == VoxelState::kUnknown;
  GainTerms g = voxelGainGiven(maps.information->state(voxel), measured_unknown, p, config);
  g.conventional = measured_unknown;
  return g;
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
  // Every ray ends within max range horizontally and max range × sin(half vertical FOV)
  // vertically of the camera.
  const Vec3d reach(config.max_range_m, config.max_range_m, config.max_range_m * std::sin(half_vfov));
  const Vec3i lo = voxelIndexOf(camera_W - reach, v), hi = voxelIndexOf(camera_W + reach, v);
  SeenCells seen(lo, hi);
  MapViewReader information(*maps.information);
  CachedBlockAccess<TsdfVoxel> measured(maps.measured->layer());
  CachedBlockAccess<PredictedVoxel> predicted(maps.predicted ? &maps.predicted->layer() : nullptr);
  // Where a predicted map exists, each ray also carries the conventional count (measured
  // UNKNOWN, stopped by measured OCCUPIED) in its own seen set; a ray runs until both its
  // tallies are stopped. Without one, the information view is the measured map and the two
  // tallies coincide.
  const bool tally_conventional = maps.predicted != nullptr;
  SeenCells seen_conventional = tally_conventional ? SeenCells(lo, hi) : SeenCells(lo, lo);
  const bool by_measured = config.occludedByMeasured();
  for (int b = 0; b < bins; ++b) {
    const double az = (b + 0.5) * bin_rad_;
    for (int e = 0; e < config.elevation_rays; ++e) {
      const double el = -half_vfov + (e + 0.5) * (2 * half_vfov / config.elevation_rays);
      const Vec3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      GainTerms& bin = bins_[size_t(b)];
      bool open = true, conventional_open = tally_conventional;
      traverseCells(camera_W, camera_W + dir * config.max_range_m, v, [&](const Vec3i& c) {
        const TsdfVoxel* m = measured.voxel(c);
        const VoxelState measured_state = m ? maps.measured->stateOf(*m) : VoxelState::kUnknown;
        if (open) {
          const VoxelState info = information.state(c);
          if (seen.insert(c)) {
            const GainTerms g = voxelGainGiven(info, measured_state == VoxelState::kUnknown,
                                               predicted.voxel(c), config);
            bin += g;
            if (!tally_conventional) bin.conventional += g.unknown;
            ++voxels_;
          }
          // Rays stop at OCCUPIED: in the measured map (scx, occlusion `measured`) or in the
          // information view.
          open = (by_measured ? measured_state : info) != VoxelState::kOccupied;
        }
        if (conventional_open) {
          if (seen_conventional.insert(c)) bin.conventional += measured_state == VoxelState::kUnknown;
          conventional_open = measured_state != VoxelState::kOccupied;
        }
        return open || conventional_open;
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
    sum += bins_[size_t(b)];
  }
  return sum;
}

double ViewpointGain::bestConventional(int samples) const {
  double best = 0;
  for (int k = 0; k < samples; ++k) {
    best = std::max(best, at(std::remainder(2 * M_PI * k / samples, 2 * M_PI)).conventional);
  }
  return best;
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
