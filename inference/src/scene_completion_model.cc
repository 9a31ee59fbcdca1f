#include "foresight/inference/scene_completion_model.h"

#include "foresight/common/check.h"
#include "model_factories.h"

namespace foresight {

std::string sceneCompletionModelNames() { return "none, palnet, unet2d"; }

void SceneCompletionModelConfig::validate(const std::string& prefix) const {
  if (model != "none" && model != "palnet" && model != "unet2d") {
    throwInvalid(prefix + ".model",
                 "'" + model + "' is not a model; allowed: " + sceneCompletionModelNames());
  }
  if (enabled() && weights.empty()) {
    throwInvalid(prefix + ".weights", "a weight file is required for model '" + model + "'");
  }
  requireInRange(prefix + ".num_threads", num_threads, 1, 256);
}

std::unique_ptr<SceneCompletionModel> loadSceneCompletionModel(
    const SceneCompletionModelConfig& config) {
  config.validate("ssc");
  FORESIGHT_CHECK(config.enabled(), "no scene-completion model is configured");
  if (config.model == "unet2d") return internal::makeUnet2dModel(config);
  return internal::makePalnetModel(config);
}

}  // namespace foresight
