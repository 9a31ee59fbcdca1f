#pragma once
/// Fixed, deterministic camera paths for benchmarks and studies that need no planner.
#include <vector>

#include "foresight/scenes/scene.h"

namespace foresight {

/// `n` camera poses (optical frame in the world) on a loop around the centre of the scene's first
/// room at 1.5 m, looking outwards while sweeping left and right and slightly up and down; the
/// body-to-camera mount `T_B_C` is applied to each body pose.
std::vector<Transform> roomLoopPoses(const Scene& scene, const Transform& T_B_C, int n);

}  // namespace foresight
