#include "foresight/pipeline/ssc_setup.h"

namespace foresight {

std::unique_ptr<SscPredictor> makeSscPredictor(const ForesightConfig& config) {
  if (!config.ssc.network.enabled()) return nullptr;
  return std::make_unique<SscPredictor>(config.ssc.predictor, config.camera.intrinsics,
                                        config.ground_truth.voxel_size_m,
                                        loadSceneCompletionModel(config.ssc.network));
}

}  // namespace foresight
