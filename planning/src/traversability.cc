#include "foresight/planning/traversability.h"

#include <algorithm>
#include <cmath>

#include "foresight/common/check.h"

namespace foresight {

void TraversabilityConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".vehicle_radius_m", vehicle_radius_m, 0.01, 2.0);
  requireInRange(prefix + ".safety_margin_m", safety_margin_m, 0.0, 2.0);
  requireInRange(prefix + ".clearing_radius_m", clearing_radius_m, 0.0, 5.0);
  // Below the vehicle radius, so the check at the vehicle keeps a sphere.
  requireInRange(prefix + ".start_tolerance_m", start_tolerance_m, 0.0, 0.9 * vehicle_radius_m);
}

bool pointTraversable(const MapView& view, const Vec3d& p, const Vec3d& current,
                      const TraversabilityConfig& config) {
  // The safety margin ramps in over its own length from the vehicle: a vehicle that the map now
  // finds inside its margin (a surface measured after it arrived there) can still leave, while
  // the collision radius holds everywhere (less the start tolerance at the vehicle itself) and
  // the full margin from one margin's length on.
  const double r = std::min(config.checkRadiusM(), config.vehicle_radius_m -
                                                       config.start_tolerance_m +
                                                       (p - current).norm());
  const double v = view.voxelSizeM();
  const Vec3i lo = voxelIndexOf(p - Vec3d::Constant(r), v), hi = voxelIndexOf(p + Vec3d::Constant(r), v);
  const double clear_sq = config.clearing_radius_m * config.clearing_radius_m;
  MapViewReader reader(view);
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Vec3i i(x, y, z);
        const Vec3d c0 = i.cast<double>() * v, c1 = c0 + Vec3d::Constant(v);
        if ((c0 - p).cwiseMax(p - c1).cwiseMax(Vec3d::Zero()).squaredNorm() > r * r) continue;
        const VoxelState s = reader.state(i);
        if (s == VoxelState::kFree) continue;
        if (s == VoxelState::kUnknown) {
          const Vec3d c = 0.5 * (c0 + c1);
          if ((c - current).squaredNorm() <= clear_sq) continue;
        }
        return false;
      }
    }
  }
  return true;
}

bool pointKnownFree(const MapView& view, const Vec3d& p, const Vec3d& current,
                    const TraversabilityConfig& config) {
  TraversabilityConfig known = config;
  known.clearing_radius_m = 0.0;
  return pointTraversable(view, p, current, known);
}

double traversableFraction(const MapView& view, const Vec3d& a, const Vec3d& b,
                           const Vec3d& current, const TraversabilityConfig& config) {
  const double len = (b - a).norm();
  const int steps = std::max(1, int(std::ceil(len / (0.5 * view.voxelSizeM()))));
  for (int s = 0; s <= steps; ++s) {
    if (!pointTraversable(view, a + (b - a) * (double(s) / steps), current, config)) {
      return s == 0 ? 0.0 : double(s - 1) / steps;
    }
  }
  return 1.0;
}

}  // namespace foresight
