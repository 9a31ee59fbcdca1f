#pragma once
/// Fixed, deterministic camera paths for benchmarks and studies that need no planner.
#include <vector>

#include "foresight/scenes/ground_truth.h"
#include "foresight/scenes/scene.h"

namespace foresight {

/// `n` camera poses (optical frame in the world) on a loop around the centre of the scene's first
/// room at 1.5 m, looking outwards while sweeping left and right and slightly up and down; the
/// body-to-camera mount `T_B_C` is applied to each body pose.
std::vector<Transform> roomLoopPoses(const Scene& scene, const Transform& T_B_C, int n);

/// Where a MAV's camera may be: for datasets and SSC evaluation without a planner.
struct ViewpointSamplerConfig {
  double min_height_m = 0.6;
  double max_height_m = 2.0;
  /// No occupied ground-truth voxel within this distance of the body position.
  double clearance_m = 0.3;
  /// Body roll and pitch: normal with this standard deviation, clipped at 3 sigma.
  double tilt_sigma_deg = 5.0;
  /// Share of the poses placed in or beside a doorway (a door chosen uniformly; the position
  /// uniform in the opening grown by `doorway_reach_m` on either side of the wall and along it),
  /// where an exploring vehicle passes and looks from one room into the next. 0 keeps the
  /// room-area sampler alone (and its random stream: older datasets re-render exactly).
  double doorway_fraction = 0.0;
  double doorway_reach_m = 1.0;

  void validate(const std::string& prefix) const;
};

/// `count` camera poses (optical frame in the world, mount `T_B_C` applied) drawn from `seed`:
/// body positions uniform over the rooms' interiors (by floor area) at a height in range, in
/// explorable free space with the clearance, yaw uniform, small roll and pitch; with
/// `doorway_fraction` > 0 that share of the poses is drawn around the scene's doorways instead
/// (same checks). Deterministic.
/// Throws std::runtime_error if no valid position is found in 10,000 tries per pose.
std::vector<Transform> sampleViewpoints(const Scene& scene, const GroundTruth& gt,
                                        const Transform& T_B_C, int count, uint64_t seed,
                                        const ViewpointSamplerConfig& config);

}  // namespace foresight
