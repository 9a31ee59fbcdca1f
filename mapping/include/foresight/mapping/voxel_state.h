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
  /// Semantic class of an occupied voxel, or kUnknownLabel if the map has no classes.
  virtual uint8_t label(const Vec3i& /*voxel*/) const { return 255; }
  virtual bool hasLabels() const { return false; }
};

}  // namespace foresight
