#include "foresight/inference/scene_completion_model.h"

#include "foresight/common/check.h"

namespace foresight {

std::string sceneCompletionModelNames() { return "none, palnet"; }

void SceneCompletionModelConfig::validate(const std::string& prefix) const {
  if (model != "none" && model != "palnet") {
    throwInvalid(prefix + ".model",
                 "'" + model + "' is not a model; allowed: " + sceneCompletionModelNames());
  }
  if (enabled() && weights.empty()) {
    throwInvalid(prefix + ".weights", "a weight file is required for model '" + model + "'");
  }
  requireInRange(prefix + ".num_threads", num_threads, 1, 256);
}

}  // namespace foresight
