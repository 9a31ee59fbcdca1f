#pragma once
/// Map views (DESIGN.md §6, thesis Table 3.1): what one planning stage sees of the measured and
/// predicted maps, and the six approaches that pick a view per stage.
#include <cmath>
#include <string>
#include <vector>

#include "foresight/mapping/predicted_map.h"
#include "foresight/mapping/tsdf_map.h"

namespace foresight {

enum class MapViewKind { kMeasured, kPredicted, kHierarchical, kHierarchical2 };

/// Names: measured, predicted, hierarchical, hierarchical2.
std::string mapViewName(MapViewKind k);
MapViewKind parseMapView(const std::string& name, const std::string& field);

/// Where a view's answer for a voxel came from.
enum class VoxelSource : uint8_t { kNone = 0, kMeasured = 1, kPredicted = 2 };

/// Which occupied rule a view applies to the measured map: the planner's (one voxel, the safe
/// side) or the one maps are scored with against ground truth (TsdfMapConfig).
enum class MeasuredRule : uint8_t { kPlanning, kScoring };

/// One view over a measured map and (except for `measured`) a predicted map. Views hold
/// pointers: both maps must outlive them.
class MapView : public VoxelStateQuery {
 public:
  /// `predicted` may be null only for kMeasured. `confidence_threshold` is hierarchical2's.
  MapView(MapViewKind kind, const TsdfMap* measured, const PredictedMap* predicted,
          double confidence_threshold = 0.55, MeasuredRule rule = MeasuredRule::kPlanning);

  MapViewKind kind() const { return kind_; }
  /// measured: the TSDF state. predicted: the predicted map's state. hierarchical: measured if
  /// observed there, else predicted. hierarchical2: measured if observed, else the prediction
  /// only where σ(|L|) ≥ threshold (free and occupied alike), else UNKNOWN.
  VoxelState state(const Vec3i& voxel) const override;
  void rowStates(const Vec3i& first, int n, VoxelState* out) const override;
  /// The state and which map gave it.
  VoxelState state(const Vec3i& voxel, VoxelSource* source) const;
  /// The view's rule on a voxel's two map entries (null: not allocated); `predicted()` is
  /// called only when the answer depends on the predicted map.
  template <typename PredictedFn>
  VoxelState resolve(const TsdfVoxel* measured, const PredictedFn& predicted,
                     VoxelSource* source) const;
  /// Probability that the returned state is right: 1 for measured voxels, σ(|L|) for predicted
  /// ones, 0.5 for UNKNOWN.
  double confidence(const Vec3i& voxel) const;
  uint8_t label(const Vec3i& voxel) const override;
  bool hasLabels() const override { return predicted_ != nullptr; }
  double voxelSizeM() const { return measured_->config().voxel_size_m; }
  const TsdfMap& measured() const { return *measured_; }
  const PredictedMap* predicted() const { return predicted_; }

 private:
  MapViewKind kind_;
  const TsdfMap* measured_;
  const PredictedMap* predicted_;
  float min_abs_log_odds_;
  float measured_occupied_distance_;
};

/// Reads a view voxel by voxel along rays or through small spheres, looking each map's block up
/// once per block instead of once per voxel (same answers as MapView::state).
class MapViewReader {
 public:
  explicit MapViewReader(const MapView& view)
      : view_(view),
        measured_(view.measured().layer()),
        predicted_(view.predicted() ? &view.predicted()->layer() : nullptr) {}
  VoxelState state(const Vec3i& voxel, VoxelSource* source) {
    return view_.resolve(measured_.voxel(voxel), [&] { return predicted_.voxel(voxel); }, source);
  }
  VoxelState state(const Vec3i& voxel) {
    VoxelSource s;
    return state(voxel, &s);
  }

 private:
  const MapView& view_;
  CachedBlockAccess<TsdfVoxel> measured_;
  CachedBlockAccess<PredictedVoxel> predicted_;
};

template <typename PredictedFn>
VoxelState MapView::resolve(const TsdfVoxel* measured, const PredictedFn& predicted,
                            VoxelSource* source) const {
  *source = VoxelSource::kNone;
  if (kind_ != MapViewKind::kPredicted) {
    const VoxelState m =
        measured ? measured_->stateOf(*measured, measured_occupied_distance_) : VoxelState::kUnknown;
    if (m != VoxelState::kUnknown || kind_ == MapViewKind::kMeasured) {
      if (m != VoxelState::kUnknown) *source = VoxelSource::kMeasured;
      return m;
    }
  }
  const PredictedVoxel* p = predicted();
  if (!p) return VoxelState::kUnknown;
  const VoxelState s = PredictedMap::stateOf(*p);
  if (s == VoxelState::kUnknown) return s;
  if (kind_ == MapViewKind::kHierarchical2 && std::abs(p->log_odds) < min_abs_log_odds_) {
    return VoxelState::kUnknown;
  }
  *source = VoxelSource::kPredicted;
  return s;
}

/// A planning approach: the view for traversability checks and the view for information gain.
struct Approach {
  std::string name;
  MapViewKind traversability;
  MapViewKind information;
  /// True if the approach needs the predicted map (and so a scene-completion model).
  bool usesPrediction() const {
    return traversability != MapViewKind::kMeasured || information != MapViewKind::kMeasured;
  }
};

/// The six approaches of Table 3.1, from conventional to over_optimistic.
const std::vector<Approach>& allApproaches();
/// Throws std::invalid_argument naming `field` and the allowed names.
const Approach& approachByName(const std::string& name, const std::string& field);

}  // namespace foresight
