#pragma once
// The constructors of the concrete networks, one per torch translation unit; private to
// inference/ so that scene_completion_model.cc dispatches without including libtorch.
#include <memory>

#include "foresight/inference/scene_completion_model.h"

namespace foresight::internal {

std::unique_ptr<SceneCompletionModel> makePalnetModel(const SceneCompletionModelConfig& config);
std::unique_ptr<SceneCompletionModel> makeUnet2dModel(const SceneCompletionModelConfig& config);

}  // namespace foresight::internal
