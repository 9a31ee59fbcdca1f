#pragma once
/// Map quality against ground truth over the explorable voxels (thesis §4.4.2, DESIGN.md §7).
/// Empty denominators give NaN, never 0 or 1.
#include <array>
#include <functional>

#include "foresight/mapping/voxel_state.h"
#include "foresight/scenes/ground_truth.h"

namespace foresight {

struct MapMetrics {
  // Counts over explorable voxels (explorable free + explorable occupied).
  int64_t explorable = 0, explorable_free = 0, explorable_occupied = 0;
  int64_t tp_free = 0;      ///< map FREE, truth free
  int64_t fp_free = 0;      ///< map FREE, truth occupied (= FN_occupied of eq. 4.6)
  int64_t tp_occupied = 0;  ///< map OCCUPIED, truth occupied
  int64_t fp_occupied = 0;  ///< map OCCUPIED, truth free
  int64_t unknown = 0;

  double precision_free = 0;        ///< eq. 4.5: tp_free / (tp_free + fp_free)
  double recall_occupied = 0;       ///< eq. 4.6 in explored regions: tp_occ / (tp_occ + fp_free)
  double recall_occupied_all = 0;   ///< tp_occ / explorable occupied
  double coverage = 0;              ///< eq. 4.7: (tp_free + tp_occ) / explorable
  double observed_fraction = 0;     ///< (explorable - unknown) / explorable
  double iou_occupied = 0;          ///< eq. 4.3 on occupied: tp_occ / (tp_occ + fp_occ + fn)
  /// Per-class IoU (eq. 4.4 terms) of occupied voxels, index = SemanticClass; NaN where the map
  /// has no classes or the class has no voxels either way. mIoU over the 11 classes present.
  std::array<double, 12> class_iou{};
  double miou = 0;
};

/// `exclude` (optional) drops voxels from every count, e.g. the measured ones when scoring what
/// a prediction adds (thesis Fig. 5.4).
MapMetrics computeMapMetrics(const VoxelStateQuery& map, const GroundTruth& gt,
                             const std::function<bool(const Vec3i&)>& exclude = {});

}  // namespace foresight
