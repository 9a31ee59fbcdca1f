#pragma once
/// The predicted map (DESIGN.md §5, thesis §3.3): scene completions fused into per-voxel log-odds
/// with an observed flag and semantic class votes, on the measured map's block grid.
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "foresight/common/enum_names.h"
#include "foresight/common/semantic_class.h"
#include "foresight/common/voxel_grid.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/mapping/voxel_state.h"

namespace foresight {

inline double logit(double p) { return std::log(p / (1.0 - p)); }
inline double sigmoid(double l) { return 1.0 / (1.0 + std::exp(-l)); }

struct PredictedVoxel {
  float log_odds = 0.0f;
  /// Fused at least once (a strategy wrote to it).
  bool observed = false;
  /// Occupied and free predictions fused so far (the counting strategy's majority state).
  uint16_t occupied_predictions = 0;
  uint16_t free_predictions = 0;
  /// The last strict majority: +1 occupied, −1 free, 0 none yet (a tie keeps it).
  int8_t majority = 0;
  /// Weighted votes of the predicted classes (index = SemanticClass).
  std::array<float, kNumSemanticClasses> votes{};
};

/// One output voxel of a scene completion, ready to fuse: the global voxel, the network's
/// occupancy probability 1 − p(empty), its most probable occupied class, and the distance from
/// the camera to the voxel centre (for the optional decay weight).
struct VoxelPrediction {
  Vec3i voxel;
  float p_occupied = 0.0f;
  uint8_t occupied_class = uint8_t(SemanticClass::kFurniture);
  float distance_m = 0.0f;
};

enum class FusionStrategyKind { kLogOdds, kNaive, kScFusion, kWeighted, kCounting };
inline constexpr EnumNameTable<FusionStrategyKind, 5> kFusionStrategyNames = {
    {{FusionStrategyKind::kLogOdds, "log_odds"},
     {FusionStrategyKind::kNaive, "naive"},
     {FusionStrategyKind::kScFusion, "scfusion"},
     {FusionStrategyKind::kWeighted, "weighted"},
     {FusionStrategyKind::kCounting, "counting"}}};

/// Names in config and records: log_odds, naive, scfusion, weighted, counting.
std::string fusionStrategyName(FusionStrategyKind k);
/// Parses a name; throws std::invalid_argument naming `field` and the allowed names.
FusionStrategyKind parseFusionStrategy(const std::string& name, const std::string& field);
/// All five, in the order above.
std::vector<FusionStrategyKind> allFusionStrategies();

/// Which voxels of a scene completion are fused (DESIGN.md §5): all of its volume, as the thesis
/// and SC-Explorer code do (the network is trained on labels for the whole volume, and what lies
/// outside the frustum is what the camera has not seen yet), or only those inside the camera
/// frustum and valid range (the ablation).
enum class FusionRegion { kVolume, kView };
inline constexpr EnumNameTable<FusionRegion, 2> kFusionRegionNames = {
    {{FusionRegion::kVolume, "volume"}, {FusionRegion::kView, "view"}}};

struct FusionConfig {
  FusionStrategyKind strategy = FusionStrategyKind::kWeighted;
  FusionRegion region = FusionRegion::kVolume;
  /// Constant probabilities of the weighted (eq. 3.9) and counting (eq. 3.10) strategies.
  double p_occupied_const = 0.675;
  double p_free_const = 0.45;
  /// SCFusion's constant occupancy probability (eq. 3.8, Wu et al. 2021).
  double p_scfusion = 0.51;
  /// Clamps of the accumulated log-odds, as probabilities.
  double clamp_min_probability = 0.12;
  double clamp_max_probability = 0.97;
  /// > 0: every update is scaled by exp(−d / decay), d the distance from the camera (not from
  /// the volume's corner, DESIGN.md §10). 0 = no decay.
  double decay_distance_m = 0.0;
  /// hierarchical2 trusts a prediction, free or occupied, when σ(|L|) reaches this (DESIGN.md
  /// §6): p ≥ t or p ≤ 1 − t. SC-Explorer's 0.55; validate() refuses a threshold a free voxel
  /// cannot reach under the clamps (above 1 − clamp_min_probability) or an occupied one (above
  /// clamp_max_probability), since hierarchical2 would then never trust that state.
  double confidence_threshold = 0.55;

  void validate(const std::string& prefix) const;
};

/// One fusion strategy: the log-odds update l_t of eqs. 3.6–3.10 for a prediction `p` of a
/// voxel in its current state, or "no write" (the voxel is left exactly as it was).
class FusionStrategy {
 public:
  explicit FusionStrategy(const FusionConfig& config);
  /// Returns false if the strategy does not write this voxel; else sets *update (may be 0, as
  /// the counting strategy's "no flip") and updates the strategy's per-voxel bookkeeping.
  bool update(float p, PredictedVoxel* voxel, float* update) const;
  const FusionConfig& config() const { return config_; }

 private:
  FusionConfig config_;
  float l_occ_, l_free_, l_scfusion_;
};

class PredictedMap : public VoxelStateQuery {
 public:
  PredictedMap(double voxel_size_m, const FusionConfig& config);

  const FusionConfig& config() const { return strategy_.config(); }
  const BlockLayer<PredictedVoxel>& layer() const { return layer_; }
  double voxelSizeM() const { return layer_.voxelSizeM(); }

  /// Fuses one scene completion (only the given voxels are touched): L += w·l_t, clamped.
  /// Returns the number of voxels written.
  int64_t fuse(const std::vector<VoxelPrediction>& predictions);

  /// UNKNOWN if never fused, OCCUPIED if L > 0, else FREE.
  VoxelState state(const Vec3i& voxel) const override;
  void rowStates(const Vec3i& first, int n, VoxelState* out) const override;
  static VoxelState stateOf(const PredictedVoxel& v) {
    if (!v.observed) return VoxelState::kUnknown;
    return v.log_odds > 0.0f ? VoxelState::kOccupied : VoxelState::kFree;
  }
  /// Majority class of the fused occupied predictions for OCCUPIED voxels, kEmpty for FREE,
  /// kUnknownLabel for UNKNOWN.
  uint8_t label(const Vec3i& voxel) const override;
  bool hasLabels() const override { return true; }
  /// Accumulated log-odds (0 where never fused).
  float logOdds(const Vec3i& voxel) const;
  bool observed(const Vec3i& voxel) const;
  size_t observedVoxelCount() const;

 private:
  FusionStrategy strategy_;
  float clamp_lo_, clamp_hi_;
  BlockLayer<PredictedVoxel> layer_;
};

}  // namespace foresight
