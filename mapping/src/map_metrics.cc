#include "foresight/mapping/map_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace foresight {
namespace {

double ratio(int64_t num, int64_t den) {
  return den > 0 ? double(num) / double(den) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

MapMetrics computeMapMetrics(const VoxelStateQuery& map, const GroundTruth& gt,
                             const std::function<bool(const Vec3i&)>& exclude) {
  MapMetrics m;
  const bool labels = map.hasLabels();
  std::array<int64_t, kNumSemanticClasses> tp{}, fp{}, fn{};
  const VoxelBox& box = gt.occupancy.box;
  // Row by row (x fastest, the box's linear order), each row's states from one rowStates call
  // over the span of its explorable voxels: maps look a block up once per run, not per voxel.
  std::vector<VoxelState> row(size_t(std::max(0, box.dims.x())));
  for (int z = 0; z < box.dims.z(); ++z) {
    for (int y = 0; y < box.dims.y(); ++y) {
      const int64_t l0 = (int64_t(z) * box.dims.y() + y) * box.dims.x();
      const Explorable* e_row = &gt.explorable[size_t(l0)];
      int x0 = 0, x1 = box.dims.x();
      while (x0 < x1 && e_row[x0] == Explorable::kNo) ++x0;
      while (x1 > x0 && e_row[x1 - 1] == Explorable::kNo) --x1;
      if (x0 == x1) continue;
      map.rowStates(box.origin + Vec3i(x0, y, z), x1 - x0, row.data());
      for (int x = x0; x < x1; ++x) {
        const Explorable e = e_row[x];
        if (e == Explorable::kNo) continue;
        const Vec3i i = box.origin + Vec3i(x, y, z);
        if (exclude && exclude(i)) continue;
        const int64_t l = l0 + x;
        const bool truth_occupied = e == Explorable::kOccupied;
        ++m.explorable;
        (truth_occupied ? m.explorable_occupied : m.explorable_free) += 1;
        const VoxelState s = row[size_t(x - x0)];
        switch (s) {
          case VoxelState::kUnknown: ++m.unknown; break;
          case VoxelState::kFree: (truth_occupied ? m.fp_free : m.tp_free) += 1; break;
          case VoxelState::kOccupied: (truth_occupied ? m.tp_occupied : m.fp_occupied) += 1; break;
        }
        if (labels) {
          const int truth = truth_occupied ? int(gt.occupancy.label[size_t(l)]) : -1;
          const int pred = s == VoxelState::kOccupied ? int(map.label(i)) : -1;
          if (truth >= 0 && truth == pred) {
            ++tp[size_t(truth)];
          } else {
            if (pred >= 0 && pred < kNumSemanticClasses) ++fp[size_t(pred)];
            if (truth >= 0) ++fn[size_t(truth)];
          }
        }
      }
    }
  }
  m.precision_free = ratio(m.tp_free, m.tp_free + m.fp_free);
  m.recall_occupied = ratio(m.tp_occupied, m.tp_occupied + m.fp_free);
  m.recall_occupied_all = ratio(m.tp_occupied, m.explorable_occupied);
  m.coverage = ratio(m.tp_free + m.tp_occupied, m.explorable);
  m.observed_fraction = ratio(m.explorable - m.unknown, m.explorable);
  m.iou_occupied =
      ratio(m.tp_occupied, m.tp_occupied + m.fp_occupied + (m.explorable_occupied - m.tp_occupied));
  double sum = 0;
  int n = 0;
  m.class_iou.fill(std::numeric_limits<double>::quiet_NaN());
  for (int c = 1; c < kNumSemanticClasses && labels; ++c) {
    m.class_iou[size_t(c)] = ratio(tp[size_t(c)], tp[size_t(c)] + fp[size_t(c)] + fn[size_t(c)]);
    if (!std::isnan(m.class_iou[size_t(c)])) {
      sum += m.class_iou[size_t(c)];
      ++n;
    }
  }
  m.miou = n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
  return m;
}

}  // namespace foresight
