#pragma once
/// Statistics of a scene and its ground truth, as JSON (written with every generated scene and
/// printed by `foresight scene info`).
#include <string>

#include "foresight/scenes/ground_truth.h"

namespace foresight {

/// Pretty JSON: objects, triangles, objects per class, rooms, doors, bounds, start, and the
/// ground-truth counts and volumes.
std::string sceneStatsJson(const Scene& scene, const GroundTruth& gt);

}  // namespace foresight
