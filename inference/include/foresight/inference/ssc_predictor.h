#pragma once
/// Frame in, placed class probabilities out: placement, encoding, network, softmax and the mask
/// of voxels the fusion may touch (DESIGN.md §5, §9).
#include <memory>

#include "foresight/common/image.h"
#include "foresight/inference/scene_completion_model.h"
#include "foresight/inference/ssc_grid_encoder.h"
#include "foresight/mapping/predicted_map.h"

namespace foresight {

struct SscPredictorConfig {
  SscPlacementConfig placement;
  /// PALNet's input (flipped TSDF on the fine grid).
  SscEncoderConfig encoder;
  /// UNet2d's input (code on the coarse grid).
  SscGridEncoderConfig grid_encoder;
  /// Planar depth range of the view mask (the measured map's valid range by default).
  double view_min_range_m = 0.1;
  double view_max_range_m = 5.0;

  void validate(const std::string& prefix) const;
};

struct SscPrediction {
  SscVolume volume;
  /// Softmax probabilities, [class][i][j][k].
  std::vector<float> probabilities;
  /// 1 where the voxel centre is inside the camera frustum and the view range.
  std::vector<uint8_t> in_view;

  float probability(int cls, int64_t coarse) const {
    return probabilities[size_t(cls) * size_t(kSscCoarseCount) + size_t(coarse)];
  }
  /// p_occ = 1 − p(empty).
  float occupancyProbability(int64_t coarse) const { return 1.0f - probability(0, coarse); }
  /// The global map voxel of coarse voxel `coarse`.
  Vec3i mapVoxel(int64_t coarse) const {
    return volume.mapVoxelOf(SscVolume::coarseFromIndex(coarse));
  }
};

/// The voxels of `prediction` a fusion may touch — every voxel of the volume, or only those in
/// view (`FusionRegion::kView`) — with p_occ, the most probable occupied class and the distance
/// of the voxel centre from `camera_W`.
std::vector<VoxelPrediction> fusionInputs(const SscPrediction& prediction, const Vec3d& camera_W,
                                          FusionRegion region);

class SscPredictor {
 public:
  /// `map_voxel_m` is the global grid's voxel (the coarse voxel).
  SscPredictor(const SscPredictorConfig& config, const CameraIntrinsics& intrinsics,
               double map_voxel_m, std::unique_ptr<SceneCompletionModel> model);

  /// Places the volume for `frame.T_W_C`, encodes the frame as the model reads it (fine TSDF or
  /// coarse grid), runs the network. `encoded`, if given, receives the network input.
  SscPrediction predict(const RgbdFrame& frame, SscInput* encoded = nullptr);

  /// The stages of predict(), for benchmarks and evaluation.
  SscVolume place(const Transform& T_W_C) const;
  SscInput encode(const RgbdFrame& frame, const SscVolume& volume) const;
  SscPrediction complete(const SscInput& input, const Transform& T_W_C);

  SceneCompletionModel& model() { return *model_; }
  const SscPredictorConfig& config() const { return config_; }

 private:
  SscPredictorConfig config_;
  CameraIntrinsics intrinsics_;
  double map_voxel_m_;
  std::unique_ptr<SceneCompletionModel> model_;
};

}  // namespace foresight
