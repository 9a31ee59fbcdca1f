#include "foresight/inference/ssc_predictor.h"

#include <algorithm>
#include <cmath>

#include "foresight/common/check.h"
#include "foresight/common/semantic_class.h"

namespace foresight {

void SscPredictorConfig::validate(const std::string& prefix) const {
  placement.validate(prefix + ".placement");
  encoder.validate(prefix + ".encoder");
  grid_encoder.validate(prefix + ".grid_encoder");
  requireInRange(prefix + ".view_min_range_m", view_min_range_m, 0.0, 100.0);
  requireAbove(prefix + ".view_max_range_m", view_max_range_m, view_min_range_m);
}

void softmaxOverClasses(std::vector<float>& logits, int num_classes) {
  FORESIGHT_CHECK(num_classes > 0 && logits.size() % size_t(num_classes) == 0,
                  "logit count is not a multiple of the class count");
  const size_t n = logits.size() / size_t(num_classes);
  // Class-major planes, so every pass runs along contiguous memory (a voxel-by-voxel loop
  // strides n floats between its classes): max, exp and sum, then scale.
  std::vector<float> m(logits.begin(), logits.begin() + long(n));
  for (int c = 1; c < num_classes; ++c) {
    const float* x = logits.data() + size_t(c) * n;
    for (size_t i = 0; i < n; ++i) m[i] = std::max(m[i], x[i]);
  }
  std::vector<double> sum(n, 0.0);
  for (int c = 0; c < num_classes; ++c) {
    float* x = logits.data() + size_t(c) * n;
    for (size_t i = 0; i < n; ++i) {
      x[i] = std::exp(x[i] - m[i]);
      sum[i] += x[i];
    }
  }
  std::vector<float> inv(n);
  for (size_t i = 0; i < n; ++i) inv[i] = float(1.0 / sum[i]);
  for (int c = 0; c < num_classes; ++c) {
    float* x = logits.data() + size_t(c) * n;
    for (size_t i = 0; i < n; ++i) x[i] *= inv[i];
  }
}

std::vector<VoxelPrediction> fusionInputs(const SscPrediction& prediction, const Vec3d& camera_W,
                                          FusionRegion region) {
  std::vector<VoxelPrediction> out;
  out.reserve(size_t(kSscCoarseCount));
  for (int64_t l = 0; l < kSscCoarseCount; ++l) {
    if (region == FusionRegion::kView && !prediction.in_view[size_t(l)]) continue;
    const Vec3i k = SscVolume::coarseFromIndex(l);
    VoxelPrediction p;
    p.voxel = prediction.volume.mapVoxelOf(k);
    p.p_occupied = prediction.occupancyProbability(l);
    int best = 1;
    for (int c = 2; c < kNumSemanticClasses; ++c) {
      if (prediction.probability(c, l) > prediction.probability(best, l)) best = c;
    }
    p.occupied_class = uint8_t(best);
    p.distance_m = float((prediction.volume.coarseCenter_W(k) - camera_W).norm());
    out.push_back(p);
  }
  return out;
}

SscPredictor::SscPredictor(const SscPredictorConfig& config, const CameraIntrinsics& intrinsics,
                           double map_voxel_m, std::unique_ptr<SceneCompletionModel> model)
    : config_(config),
      intrinsics_(intrinsics),
      map_voxel_m_(map_voxel_m),
      model_(std::move(model)) {
  FORESIGHT_CHECK(model_ != nullptr, "SscPredictor needs a model");
}

SscVolume SscPredictor::place(const Transform& T_W_C) const {
  return placeSscVolume(T_W_C, config_.placement, map_voxel_m_);
}

SscInput SscPredictor::encode(const RgbdFrame& frame, const SscVolume& volume) const {
  if (model_->inputKind() == SscInputKind::kCoarseGrid) {
    return SscInput{volume, frame.depth.width, frame.depth.height, {}, {}, {}, 0,
                    encodeSscGrid(frame.depth, intrinsics_, frame.T_W_C, volume,
                                  config_.grid_encoder)};
  }
  return encodeSscFrame(frame.depth, intrinsics_, frame.T_W_C, volume, config_.encoder);
}

SscPrediction SscPredictor::complete(const SscInput& input, const Transform& T_W_C) {
  std::vector<float> logits = model_->predictLogits(input);
  FORESIGHT_CHECK(int64_t(logits.size()) == kNumSemanticClasses * kSscCoarseCount,
                  "model returned the wrong number of logits");
  softmaxOverClasses(logits, kNumSemanticClasses);
  return SscPrediction{input.volume, std::move(logits),
                       coarseViewMask(input.volume, intrinsics_, T_W_C, config_.view_min_range_m,
                                      config_.view_max_range_m)};
}

SscPrediction SscPredictor::predict(const RgbdFrame& frame, SscInput* encoded) {
  SscInput input = encode(frame, place(frame.T_W_C));
  SscPrediction p = complete(input, frame.T_W_C);
  if (encoded) *encoded = std::move(input);
  return p;
}

}  // namespace foresight
