#include "foresight/mapping/map_views.h"

#include <cmath>

#include "foresight/common/check.h"

namespace foresight {

std::string mapViewName(MapViewKind k) {
  switch (k) {
    case MapViewKind::kMeasured: return "measured";
    case MapViewKind::kPredicted: return "predicted";
    case MapViewKind::kHierarchical: return "hierarchical";
    case MapViewKind::kHierarchical2: return "hierarchical2";
  }
  return "?";
}

MapViewKind parseMapView(const std::string& name, const std::string& field) {
  for (MapViewKind k : {MapViewKind::kMeasured, MapViewKind::kPredicted, MapViewKind::kHierarchical,
                        MapViewKind::kHierarchical2}) {
    if (mapViewName(k) == name) return k;
  }
  throwInvalid(field, "got '" + name + "', allowed: measured, predicted, hierarchical, hierarchical2");
}

MapView::MapView(MapViewKind kind, const TsdfMap* measured, const PredictedMap* predicted,
                 double confidence_threshold, MeasuredRule rule)
    : kind_(kind),
      measured_(measured),
      predicted_(predicted),
      // 1e-5 below the threshold's log-odds: a threshold equal to a fusion constant (0.55 and a
      // free update of logit(0.45)) trusts that voxel, instead of leaving it to float rounding.
      min_abs_log_odds_(float(logit(confidence_threshold)) - 1e-5f) {
  FORESIGHT_CHECK(measured_ != nullptr, "a map view needs the measured map");
  measured_occupied_distance_ = rule == MeasuredRule::kScoring ? measured_->scoringOccupiedDistance()
                                                               : measured_->occupiedDistance();
  FORESIGHT_CHECK(kind == MapViewKind::kMeasured || predicted_ != nullptr,
                  "this map view needs the predicted map");
}

void MapView::rowStates(const Vec3i& first, int n, VoxelState* out) const {
  MapViewReader reader(*this);
  for (int k = 0; k < n; ++k) out[k] = reader.state(first + Vec3i(k, 0, 0));
}

VoxelState MapView::state(const Vec3i& voxel) const {
  VoxelSource s;
  return state(voxel, &s);
}

VoxelState MapView::state(const Vec3i& voxel, VoxelSource* source) const {
  return resolve(
      measured_->layer().voxel(voxel),
      [&]() -> const PredictedVoxel* { return predicted_ ? predicted_->layer().voxel(voxel) : nullptr; },
      source);
}

double MapView::confidence(const Vec3i& voxel) const {
  VoxelSource s;
  state(voxel, &s);
  switch (s) {
    case VoxelSource::kMeasured: return 1.0;
    case VoxelSource::kPredicted: return sigmoid(std::abs(predicted_->logOdds(voxel)));
    case VoxelSource::kNone: break;
  }
  return 0.5;
}

uint8_t MapView::label(const Vec3i& voxel) const {
  VoxelSource s;
  const VoxelState st = state(voxel, &s);
  if (st == VoxelState::kUnknown) return kUnknownLabel;
  if (st == VoxelState::kFree) return uint8_t(SemanticClass::kEmpty);
  // Occupied: the predicted map's class where it has one (the TSDF has no classes).
  if (predicted_ && predicted_->state(voxel) == VoxelState::kOccupied) return predicted_->label(voxel);
  return kUnknownLabel;
}

const std::vector<Approach>& allApproaches() {
  using K = MapViewKind;
  static const std::vector<Approach> kApproaches = {
      {"conventional", K::kMeasured, K::kMeasured},
      {"conservative", K::kMeasured, K::kHierarchical},
      {"conservative_plus", K::kMeasured, K::kPredicted},
      {"cautiously_optimistic", K::kHierarchical2, K::kHierarchical2},
      {"optimistic", K::kHierarchical, K::kHierarchical},
      {"over_optimistic", K::kPredicted, K::kPredicted},
  };
  return kApproaches;
}

const Approach& approachByName(const std::string& name, const std::string& field) {
  std::string names;
  for (const Approach& a : allApproaches()) {
    if (a.name == name) return a;
    names += (names.empty() ? "" : ", ") + a.name;
  }
  throwInvalid(field, "got '" + name + "', allowed: " + names);
}

}  // namespace foresight
