#pragma once
/// The measured map (DESIGN.md §5, Voxblox): a voxel-hashed TSDF layer and its voxel states.
#include <string>
#include <vector>

#include "foresight/common/semantic_class.h"
#include "foresight/common/voxel_grid.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/mapping/voxel_state.h"

namespace foresight {

struct TsdfVoxel {
  float distance = 0.0f;  ///< signed distance to the surface along the ray (m), truncated
  float weight = 0.0f;
  Rgb color;
  /// Measured surface points that fell inside this voxel's cube (saturating at 255; counted by
  /// the projective integrator's surface-point pass, every second image row). In the byte the struct
  /// pads to anyway: a voxel stays 12 bytes.
  uint8_t hits = 0;
};
static_assert(sizeof(TsdfVoxel) == 12, "the hit count must stay in the pad byte");

struct TsdfMapConfig {
  double voxel_size_m = kDefaultVoxelSizeM;
  double truncation_m = 0.32;  ///< 4 voxels (thesis Table 4.2)
  /// Below this weight a voxel counts as unobserved.
  double min_weight = 1e-4;
  /// Occupied if the distance is at most this (default: one voxel, DESIGN.md §5); <= 0 = voxel size.
  /// The planner's rule: it keeps a band in front of every surface occupied, the safe side.
  double occupied_distance_m = 0.0;
  /// The rule a map is scored with against ground truth (DESIGN.md §7), which marks a voxel
  /// occupied only where a surface passes through its cube: occupied if the distance is at most
  /// this; <= 0 = 3/8 of a voxel. Half a voxel (the cube's half-width) is exact for surfaces
  /// along the grid axes, but a surface on a voxel face (the floor at z = 0) puts the voxel
  /// above it at exactly that distance, which depth noise splits either way; 3/8 scored a
  /// scripted apartment tour best of 3/8, 1/2, 5/8 and 3/4 (tests/studies/test_tour_coverage).
  /// With the planner's one-voxel rule, the true free voxels in front of every surface (~10 % of
  /// a home's explorable space) could never count as covered.
  double scoring_occupied_distance_m = 0.0;
  /// The planner's rule also marks OCCUPIED every observed voxel a measured surface point fell
  /// in (hits > 0), whatever its mean distance. A surface thinner than a voxel that lies between
  /// two voxel centres (a 3.4 cm desk top between centres 2 and 2.6 cm from it) is otherwise
  /// carved FREE by the rays that pass the centres when it is seen from its own height: traced
  /// on large_flat 102 seed 3 in SC-Explorer's regime, where the vehicle then flew into the
  /// desk. The scoring rule does not read hits.
  bool hit_occupancy = false;

  double occupiedDistanceM() const { return occupied_distance_m > 0 ? occupied_distance_m : voxel_size_m; }
  double scoringOccupiedDistanceM() const {
    return scoring_occupied_distance_m > 0 ? scoring_occupied_distance_m : 0.375 * voxel_size_m;
  }
  void validate(const std::string& prefix) const;
};

class TsdfMap : public VoxelStateQuery {
 public:
  explicit TsdfMap(const TsdfMapConfig& config);

  const TsdfMapConfig& config() const { return config_; }
  BlockLayer<TsdfVoxel>& layer() { return layer_; }
  const BlockLayer<TsdfVoxel>& layer() const { return layer_; }

  /// UNKNOWN if weight < min_weight, OCCUPIED if distance <= occupied distance (or, with
  /// hit_occupancy, if a surface point fell in it), else FREE.
  VoxelState state(const Vec3i& voxel) const override;
  void rowStates(const Vec3i& first, int n, VoxelState* out) const override;
  VoxelState stateOf(const TsdfVoxel& v) const {
    if (v.weight < min_weight_) return VoxelState::kUnknown;
    return v.distance <= occupied_distance_ || (hit_occupancy_ && v.hits > 0)
               ? VoxelState::kOccupied
               : VoxelState::kFree;
  }
  /// The state under another occupied distance (the scoring rule, scoringOccupiedDistance()).
  VoxelState stateOf(const TsdfVoxel& v, float occupied_distance_m) const {
    if (v.weight < min_weight_) return VoxelState::kUnknown;
    return v.distance <= occupied_distance_m ? VoxelState::kOccupied : VoxelState::kFree;
  }
  float occupiedDistance() const { return occupied_distance_; }
  float scoringOccupiedDistance() const { return scoring_occupied_distance_; }
  /// States of many voxels at once, reusing the last block between neighbours.
  void states(const std::vector<Vec3i>& voxels, std::vector<VoxelState>* out) const;

  /// Number of voxels with weight >= min_weight.
  size_t observedVoxelCount() const;

 private:
  TsdfMapConfig config_;
  float min_weight_;
  float occupied_distance_, scoring_occupied_distance_;
  bool hit_occupancy_;
  BlockLayer<TsdfVoxel> layer_;
};

}  // namespace foresight
