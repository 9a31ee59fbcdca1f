#pragma once
/// What the planner reads of the maps for one approach (DESIGN.md §6, §8).
#include "foresight/mapping/map_views.h"

namespace foresight {

struct PlanningMaps {
  const TsdfMap* measured = nullptr;
  /// Null when the approach runs without scene completion (conventional).
  const PredictedMap* predicted = nullptr;
  const MapView* traversability = nullptr;
  const MapView* information = nullptr;
};

}  // namespace foresight
