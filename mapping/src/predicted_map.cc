#include "foresight/mapping/predicted_map.h"

#include <algorithm>
#include <stdexcept>

#include "foresight/common/check.h"

namespace foresight {

std::string fusionStrategyName(FusionStrategyKind k) {
  return std::string(enumName(kFusionStrategyNames, k));
}

std::vector<FusionStrategyKind> allFusionStrategies() {
  std::vector<FusionStrategyKind> out;
  for (const auto& e : kFusionStrategyNames) out.push_back(e.value);
  return out;
}

FusionStrategyKind parseFusionStrategy(const std::string& name, const std::string& field) {
  const auto k = parseEnumName(kFusionStrategyNames, name);
  if (!k) throwInvalid(field, "got '" + name + "', allowed: " + enumNameList(kFusionStrategyNames));
  return *k;
}

void FusionConfig::validate(const std::string& prefix) const {
  const double eps = 1e-6;
  requireInRange(prefix + ".p_occupied_const", p_occupied_const, 0.5 + eps, 1 - eps);
  requireInRange(prefix + ".p_free_const", p_free_const, eps, 0.5 - eps);
  requireInRange(prefix + ".p_scfusion", p_scfusion, 0.5 + eps, 1 - eps);
  requireInRange(prefix + ".clamp_min_probability", clamp_min_probability, eps, 0.5 - eps);
  requireInRange(prefix + ".clamp_max_probability", clamp_max_probability, 0.5 + eps, 1 - eps);
  requireInRange(prefix + ".decay_distance_m", decay_distance_m, 0.0, 1000.0);
  requireInRange(prefix + ".confidence_threshold", confidence_threshold, 0.5,
                 std::min(1.0 - clamp_min_probability, clamp_max_probability));
}

FusionStrategy::FusionStrategy(const FusionConfig& config)
    : config_(config),
      l_occ_(float(logit(config.p_occupied_const))),
      l_free_(float(logit(config.p_free_const))),
      l_scfusion_(float(logit(config.p_scfusion))) {}

bool FusionStrategy::update(float p, PredictedVoxel* v, float* l) const {
  // Network probabilities are capped away from 0 and 1 so logit stays finite (the thesis's ROS
  // node caps at 1 − 1e−8; float needs a wider margin).
  const float pc = std::clamp(p, 1e-6f, 1.0f - 1e-6f);
  const bool occupied = p > 0.5f;
  switch (config_.strategy) {
    case FusionStrategyKind::kLogOdds:  // eq. 3.6
      *l = float(logit(pc));
      return true;
    case FusionStrategyKind::kNaive:  // eq. 3.7: occupied predictions, or unobserved voxels
      if (!occupied && v->observed) return false;
      *l = float(logit(pc));
      return true;
    case FusionStrategyKind::kScFusion:  // eq. 3.8: occupied predictions only, constant
      if (!occupied) return false;
      *l = l_scfusion_;
      return true;
    case FusionStrategyKind::kWeighted:  // eq. 3.9
      *l = occupied ? l_occ_ : l_free_;
      return true;
    case FusionStrategyKind::kCounting: {  // eq. 3.10: only when the majority state flips
      if (occupied) {
        v->occupied_predictions = uint16_t(std::min<int>(v->occupied_predictions + 1, 65535));
      } else {
        v->free_predictions = uint16_t(std::min<int>(v->free_predictions + 1, 65535));
      }
      const int now = v->occupied_predictions > v->free_predictions   ? 1
                      : v->occupied_predictions < v->free_predictions ? -1
                                                                       : 0;
      *l = 0.0f;
      if (now != 0 && now != v->majority) {  // a tie keeps the previous majority
        *l = occupied ? l_occ_ : l_free_;
        v->majority = int8_t(now);
      }
      return true;
    }
  }
  return false;
}

PredictedMap::PredictedMap(double voxel_size_m, const FusionConfig& config)
    : strategy_(config),
      clamp_lo_(float(logit(config.clamp_min_probability))),
      clamp_hi_(float(logit(config.clamp_max_probability))),
      layer_(voxel_size_m) {
  config.validate("fusion");
}

int64_t PredictedMap::fuse(const std::vector<VoxelPrediction>& predictions) {
  const double decay = config().decay_distance_m;
  int64_t written = 0;
  for (const VoxelPrediction& p : predictions) {
    PredictedVoxel probe = {};
    const PredictedVoxel* existing = layer_.voxel(p.voxel);
    if (existing) probe = *existing;
    float l = 0.0f;
    if (!strategy_.update(p.p_occupied, &probe, &l)) continue;
    const float w = decay > 0 ? float(std::exp(-double(p.distance_m) / decay)) : 1.0f;
    probe.log_odds = std::clamp(probe.log_odds + w * l, clamp_lo_, clamp_hi_);
    probe.observed = true;
    const int cls = p.p_occupied > 0.5f ? int(p.occupied_class) : int(SemanticClass::kEmpty);
    probe.votes[size_t(cls)] += w;
    layer_.allocateVoxel(p.voxel) = probe;
    ++written;
  }
  return written;
}

void PredictedMap::rowStates(const Vec3i& first, int n, VoxelState* out) const {
  CachedBlockAccess<PredictedVoxel> access(layer_);
  for (int k = 0; k < n; ++k) {
    const PredictedVoxel* v = access.voxel(first + Vec3i(k, 0, 0));
    out[k] = v ? stateOf(*v) : VoxelState::kUnknown;
  }
}

VoxelState PredictedMap::state(const Vec3i& voxel) const {
  const PredictedVoxel* v = layer_.voxel(voxel);
  return v ? stateOf(*v) : VoxelState::kUnknown;
}

uint8_t PredictedMap::label(const Vec3i& voxel) const {
  const PredictedVoxel* v = layer_.voxel(voxel);
  if (!v || !v->observed) return kUnknownLabel;
  if (v->log_odds <= 0.0f) return uint8_t(SemanticClass::kEmpty);
  int best = int(SemanticClass::kFurniture);
  float best_votes = 0.0f;
  for (int c = 1; c < kNumSemanticClasses; ++c) {
    if (v->votes[size_t(c)] > best_votes) {
      best = c;
      best_votes = v->votes[size_t(c)];
    }
  }
  return uint8_t(best);
}

float PredictedMap::logOdds(const Vec3i& voxel) const {
  const PredictedVoxel* v = layer_.voxel(voxel);
  return v ? v->log_odds : 0.0f;
}

bool PredictedMap::observed(const Vec3i& voxel) const {
  const PredictedVoxel* v = layer_.voxel(voxel);
  return v && v->observed;
}

size_t PredictedMap::observedVoxelCount() const {
  size_t n = 0;
  for (const Vec3i& b : layer_.sortedBlockIndices()) {
    for (const PredictedVoxel& v : layer_.block(b)->voxels) n += v.observed;
  }
  return n;
}

}  // namespace foresight
