#include "foresight/studies/scripted_tour.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "foresight/common/check.h"

namespace foresight {

void ScriptedTourConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".height_m", height_m, 0.3, 5.0);
  requireInRange(prefix + ".speed_m_s", speed_m_s, 0.05, 5.0);
  requireInRange(prefix + ".acceleration_m_s2", acceleration_m_s2, 0.05, 20.0);
  requireInRange(prefix + ".yaw_rate_rad_s", yaw_rate_rad_s, 0.05, 5.0);
  requireInRange(prefix + ".door_approach_m", door_approach_m, 0.1, 3.0);
  requireInRange(prefix + ".clearance_m", clearance_m, 0.0, 1.0);
  for (size_t i = 0; i < extra_turn_heights_m.size(); ++i) {
    requireInRange(prefix + ".extra_turn_heights_m[" + std::to_string(i) + "]",
                   extra_turn_heights_m[i], 0.3, 5.0);
  }
}

namespace {

bool segmentClear(const GroundTruth& gt, const Vec3d& a, const Vec3d& b, double r) {
  const double len = (b - a).norm();
  const int steps = std::max(1, int(std::ceil(len / (0.5 * gt.occupancy.voxel_size_m))));
  for (int s = 0; s <= steps; ++s) {
    if (!gt.clearOfOccupied(a + (b - a) * (double(s) / steps), r)) return false;
  }
  return true;
}

int roomOf(const Scene& scene, const Vec3d& p) {
  for (size_t r = 0; r < scene.rooms.size(); ++r) {
    const Aabb& b = scene.rooms[r].interior;
    if (p.x() >= b.min.x() && p.x() <= b.max.x() && p.y() >= b.min.y() && p.y() <= b.max.y()) {
      return int(r);
    }
  }
  return -1;
}

}  // namespace

void ScriptedTour::push(const Vec3d& to, double yaw_to) {
  VehicleLimits limits;
  limits.max_speed_m_s = config_.speed_m_s;
  limits.max_acceleration_m_s2 = config_.acceleration_m_s2;
  limits.max_yaw_rate_rad_s = config_.yaw_rate_rad_s;
  segments_.push_back({duration(), TrajectorySegment(position_, yaw_, to, yaw_to, limits)});
  position_ = to;
  yaw_ = yaw_to;
}

void ScriptedTour::turnTo(double yaw) {
  if (std::abs(std::remainder(yaw - yaw_, 2 * M_PI)) < 1e-6) return;
  push(position_, yaw);
}

void ScriptedTour::moveTo(const Vec3d& p) {
  const Vec3d d = p - position_;
  if (d.norm() < 1e-6) return;
  if (Vec2d(d.x(), d.y()).norm() > 1e-3) turnTo(std::atan2(d.y(), d.x()));
  push(p, yaw_);
}

ScriptedTour::ScriptedTour(const Scene& scene, const GroundTruth& gt,
                           const ScriptedTourConfig& config)
    : config_(config) {
  config.validate("tour");
  position_ = scene.T_W_start.translation();
  const Vec3d x = scene.T_W_start.linear().col(0);
  yaw_ = std::atan2(x.y(), x.x());
  const double h = config.height_m;
  auto atHeight = [&](Vec3d p) {
    p.z() = h;
    return p;
  };
  // Rise (or sink) to the tour height first.
  moveTo(atHeight(position_));
  const int start = roomOf(scene, position_);
  std::vector<bool> seen(scene.rooms.size(), false);
  // Door centre and its two approach points, ordered from room `from`.
  auto doorPath = [&](const Door& door, int from) {
    const Vec3d c = atHeight(door.opening.center());
    const Vec3d size = door.opening.size();
    Vec3d n = size.x() < size.y() ? Vec3d::UnitX() : Vec3d::UnitY();  // through the wall
    const Vec3d from_centre = atHeight(scene.rooms[size_t(from)].interior.center());
    if ((from_centre - c).dot(n) < 0) n = -n;  // n points into `from`
    return std::vector<Vec3d>{c + n * config.door_approach_m, c, c - n * config.door_approach_m};
  };
  auto pathClear = [&](const std::vector<Vec3d>& pts) {
    Vec3d a = position_;
    for (const Vec3d& b : pts) {
      if (!segmentClear(gt, a, b, config.clearance_m)) return false;
      a = b;
    }
    return true;
  };
  std::function<void(int)> visit = [&](int r) {
    seen[size_t(r)] = true;
    const Vec3d centre = atHeight(scene.rooms[size_t(r)].interior.center());
    if (pathClear({centre})) {
      moveTo(centre);
      visited_.push_back(scene.rooms[size_t(r)].name);
      // A full turn, in four quarter turns so every heading is seen; again at each further
      // height that can be reached straight up or down, then back to the tour height.
      for (int q = 0; q < 4; ++q) push(position_, yaw_ + M_PI / 2);
      for (const double z : config.extra_turn_heights_m) {
        Vec3d p = centre;
        p.z() = z;
        if (!segmentClear(gt, centre, p, config.clearance_m)) continue;
        moveTo(p);
        for (int q = 0; q < 4; ++q) push(position_, yaw_ + M_PI / 2);
        moveTo(centre);
      }
    } else {
      skipped_.push_back(scene.rooms[size_t(r)].name + " (centre not reachable)");
    }
    const Vec3d here = position_;
    for (const Door& d : scene.doors) {
      const int other = d.room_a == r ? d.room_b : d.room_b == r ? d.room_a : -1;
      if (other < 0 || seen[size_t(other)]) continue;
      const std::vector<Vec3d> through = doorPath(d, r);
      if (!pathClear(through)) {
        seen[size_t(other)] = true;
        skipped_.push_back(scene.rooms[size_t(other)].name + " (door not passable)");
        continue;
      }
      for (const Vec3d& p : through) moveTo(p);
      visit(other);
      // Back the same way.
      const std::vector<Vec3d> back = doorPath(d, other);
      for (const Vec3d& p : back) moveTo(p);
      if (pathClear({here})) moveTo(here);
    }
  };
  if (start >= 0) visit(start);
}

TrajectoryPoint ScriptedTour::at(double t) const {
  if (segments_.empty()) {
    TrajectoryPoint p;
    p.position_W = position_;
    p.yaw_rad = yaw_;
    return p;
  }
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double v, const TourSegment& s) { return v < s.t0; });
  const TourSegment& s = it == segments_.begin() ? segments_.front() : *(it - 1);
  return s.motion.at(t - s.t0);
}

double ScriptedTour::pathLengthM() const {
  double l = 0;
  for (const TourSegment& s : segments_) l += s.motion.length();
  return l;
}

}  // namespace foresight
