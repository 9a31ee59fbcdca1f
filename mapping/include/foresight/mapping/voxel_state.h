#pragma once
/// The three-valued state every map answers (DESIGN.md §5).
#include <cstdint>

#include "foresight/common/types.h"

namespace foresight {

enum class VoxelState : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

/// Anything that answers per-voxel state queries on the global grid: maps and map views.
class VoxelStateQuery {
 public:
  virtual ~VoxelStateQuery() = default;
  virtual VoxelState state(const Vec3i& voxel) const = 0;
  /// out[k] = state(first + (k, 0, 0)) for k < n: what passes over a whole box ask, row by
  /// row. Maps override it to look each block up once per run of voxels instead of once per
  /// voxel; the answers are state()'s.
  virtual void rowStates(const Vec3i& first, int n, VoxelState* out) const {
    for (int k = 0; k < n; ++k) out[k] = state(first + Vec3i(k, 0, 0));
  }
  /// Semantic class of an occupied voxel, or kUnknownLabel if the map has no classes.
  virtual uint8_t label(const Vec3i& /*voxel*/) const { return 255; }
  virtual bool hasLabels() const { return false; }
};

}  // namespace foresight
