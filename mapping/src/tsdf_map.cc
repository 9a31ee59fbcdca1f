#include "foresight/mapping/tsdf_map.h"

#include "foresight/common/check.h"

namespace foresight {

void TsdfMapConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".voxel_size_m", voxel_size_m, 0.01, 1.0);
  requireInRange(prefix + ".truncation_m", truncation_m, voxel_size_m, 20 * voxel_size_m);
  requireInRange(prefix + ".min_weight", min_weight, 0.0, 1e3);
  requireInRange(prefix + ".occupied_distance_m", occupied_distance_m, 0.0, truncation_m);
  requireInRange(prefix + ".scoring_occupied_distance_m", scoring_occupied_distance_m, 0.0,
                 truncation_m);
}

TsdfMap::TsdfMap(const TsdfMapConfig& config)
    : config_(config),
      min_weight_(float(config.min_weight)),
      occupied_distance_(float(config.occupiedDistanceM())),
      scoring_occupied_distance_(float(config.scoringOccupiedDistanceM())),
      hit_occupancy_(config.hit_occupancy),
      layer_(config.voxel_size_m) {
  config_.validate("mapping");
}

VoxelState TsdfMap::state(const Vec3i& voxel) const {
  const TsdfVoxel* v = layer_.voxel(voxel);
  return v ? stateOf(*v) : VoxelState::kUnknown;
}

void TsdfMap::rowStates(const Vec3i& first, int n, VoxelState* out) const {
  CachedBlockAccess<TsdfVoxel> access(layer_);
  for (int k = 0; k < n; ++k) {
    const TsdfVoxel* v = access.voxel(first + Vec3i(k, 0, 0));
    out[k] = v ? stateOf(*v) : VoxelState::kUnknown;
  }
}

void TsdfMap::states(const std::vector<Vec3i>& voxels, std::vector<VoxelState>* out) const {
  out->resize(voxels.size());
  CachedBlockAccess<TsdfVoxel> access(layer_);
  for (size_t i = 0; i < voxels.size(); ++i) {
    const TsdfVoxel* v = access.voxel(voxels[i]);
    (*out)[i] = v ? stateOf(*v) : VoxelState::kUnknown;
  }
}

size_t TsdfMap::observedVoxelCount() const {
  size_t n = 0;
  for (const Vec3i& b : layer_.sortedBlockIndices()) {
    for (const auto& v : layer_.block(b)->voxels) n += v.weight >= min_weight_;
  }
  return n;
}

}  // namespace foresight
