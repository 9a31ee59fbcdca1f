#include "foresight/studies/camera_paths.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "foresight/common/check.h"
#include "foresight/common/random.h"

namespace foresight {

std::vector<Transform> roomLoopPoses(const Scene& scene, const Transform& T_B_C, int n) {
  Aabb room = scene.bounds;
  if (!scene.rooms.empty()) room = scene.rooms.front().interior;
  const Vec3d c = room.center();
  const double rx = 0.3 * room.size().x(), ry = 0.3 * room.size().y();
  std::vector<Transform> out;
  for (int k = 0; k < n; ++k) {
    const double s = 2 * M_PI * k / n;
    Transform T_W_B = Transform::Identity();
    T_W_B.translation() = Vec3d(c.x() + rx * std::cos(s), c.y() + ry * std::sin(s), 1.5);
    T_W_B.linear() = (Eigen::AngleAxisd(s + 0.8 * std::sin(3 * s), Vec3d::UnitZ()) *
                      Eigen::AngleAxisd(0.15 * std::sin(5 * s), Vec3d::UnitY()))
                         .toRotationMatrix();
    out.push_back(T_W_B * T_B_C);
  }
  return out;
}

void ViewpointSamplerConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".min_height_m", min_height_m, 0.0, 10.0);
  requireAbove(prefix + ".max_height_m", max_height_m, min_height_m);
  requireInRange(prefix + ".clearance_m", clearance_m, 0.0, 2.0);
  requireInRange(prefix + ".tilt_sigma_deg", tilt_sigma_deg, 0.0, 30.0);
  requireInRange(prefix + ".doorway_fraction", doorway_fraction, 0.0, 1.0);
  requireInRange(prefix + ".doorway_reach_m", doorway_reach_m, 0.0, 5.0);
}


std::vector<Transform> sampleViewpoints(const Scene& scene, const GroundTruth& gt,
                                        const Transform& T_B_C, int count, uint64_t seed,
                                        const ViewpointSamplerConfig& config) {
  config.validate("viewpoints");
  std::vector<Aabb> rooms;
  std::vector<double> cumulative_area;
  double area = 0.0;
  for (const Room& r : scene.rooms) {
    rooms.push_back(r.interior);
    area += std::max(0.0, r.interior.size().x() * r.interior.size().y());
    cumulative_area.push_back(area);
  }
  if (rooms.empty()) {
    rooms.push_back(scene.bounds);
    cumulative_area.push_back(1.0);
    area = 1.0;
  }
  Rng rng(hash64(seed, 0x766965u));
  const double tilt_max = 3.0 * config.tilt_sigma_deg * M_PI / 180.0;
  auto tilt = [&] {
    return std::clamp(rng.normal() * config.tilt_sigma_deg * M_PI / 180.0, -tilt_max, tilt_max);
  };
  // Doorways as horizontal boxes: the opening grown by the reach across the wall (its thin
  // axis) and along it.
  std::vector<Aabb> doorways;
  for (const Door& d : scene.doors) {
    Aabb b = d.opening;
    const Vec3d size = b.size();
    const int across = size.x() < size.y() ? 0 : 1;
    b.min[across] -= config.doorway_reach_m;
    b.max[across] += config.doorway_reach_m;
    b.min[1 - across] -= 0.5 * config.doorway_reach_m;
    b.max[1 - across] += 0.5 * config.doorway_reach_m;
    doorways.push_back(b);
  }
  const bool use_doorways = config.doorway_fraction > 0.0 && !doorways.empty();
  std::vector<Transform> out;
  for (int k = 0; k < count; ++k) {
    bool found = false;
    // Drawn once per pose (not per attempt), so the share holds whatever the rejection rates.
    const bool at_doorway = use_doorways && rng.uniform(0.0, 1.0) < config.doorway_fraction;
    for (int attempt = 0; attempt < 10000 && !found; ++attempt) {
      const Aabb* box = nullptr;
      if (at_doorway) {
        box = &doorways[std::min(size_t(rng.uniform(0.0, double(doorways.size()))),
                                 doorways.size() - 1)];
      } else {
        const double pick = rng.uniform(0.0, area);
        const size_t room = size_t(std::lower_bound(cumulative_area.begin(),
                                                    cumulative_area.end(), pick) -
                                   cumulative_area.begin());
        box = &rooms[std::min(room, rooms.size() - 1)];
      }
      const Aabb& b = *box;
      const Vec3d p(rng.uniform(b.min.x(), b.max.x()), rng.uniform(b.min.y(), b.max.y()),
                    rng.uniform(config.min_height_m, config.max_height_m));
      const double yaw = rng.uniform(-M_PI, M_PI), roll = tilt(), pitch = tilt();
      if (gt.explorableAt(voxelIndexOf(p, gt.occupancy.voxel_size_m)) != Explorable::kFree) continue;
      if (!gt.clearOfOccupied(p, config.clearance_m)) continue;
      Transform T_W_B = Transform::Identity();
      T_W_B.translation() = p;
      T_W_B.linear() = (Eigen::AngleAxisd(yaw, Vec3d::UnitZ()) *
                        Eigen::AngleAxisd(pitch, Vec3d::UnitY()) *
                        Eigen::AngleAxisd(roll, Vec3d::UnitX()))
                           .toRotationMatrix();
      out.push_back(T_W_B * T_B_C);
      found = true;
    }
    if (!found) {
      throw std::runtime_error("scene '" + scene.name +
                               "': no valid viewpoint found in 10000 tries (clearance " +
                               std::to_string(config.clearance_m) + " m)");
    }
  }
  return out;
}

}  // namespace foresight
