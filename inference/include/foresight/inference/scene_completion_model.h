#pragma once
/// The interface every scene-completion network implements (DESIGN.md §9), so the pipeline
/// never sees libtorch: PALNet (the thesis network) and UNet2d (the project's real-time network).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "foresight/inference/ssc_encoder.h"

namespace foresight {

/// Which encoding of the frame a network reads.
enum class SscInputKind {
  kFineTsdf,    ///< SscInput::tsdf, depth and position (encodeSscFrame): PALNet
  kCoarseGrid,  ///< SscInput::grid (encodeSscGrid): UNet2d
};

class SceneCompletionModel {
 public:
  virtual ~SceneCompletionModel() = default;
  /// Short name for records and tables, e.g. "palnet".
  virtual std::string name() const = 0;
  virtual SscInputKind inputKind() const = 0;
  /// Raw logits of the 12 classes on the coarse grid: [class][i][j][k], 12 × 60·36·60 values.
  virtual std::vector<float> predictLogits(const SscInput& input) = 0;
};

/// Which network, and where its weights are.
struct SceneCompletionModelConfig {
  /// "none" (no network: the conventional approach never loads one), "palnet" or "unet2d".
  std::string model = "none";
  /// Weight file; relative paths are resolved by the caller (the pipeline: against the config
  /// file's folder).
  std::string weights;
  /// libtorch intra-op threads (libtorch defaults to 1 here, PLATFORM.md).
  int num_threads = 2;

  bool enabled() const { return model != "none"; }
  void validate(const std::string& prefix) const;
};

/// The model names `SceneCompletionModelConfig::model` accepts, for messages.
std::string sceneCompletionModelNames();

/// Loads the configured network. Throws std::invalid_argument naming the file and the problem
/// (missing or unreadable file, not a weight dictionary, a missing, extra or mis-shaped tensor).
/// Requires config.enabled().
std::unique_ptr<SceneCompletionModel> loadSceneCompletionModel(
    const SceneCompletionModelConfig& config);

/// Softmax over the class axis of `logits` ([class][voxel]) in place.
void softmaxOverClasses(std::vector<float>& logits, int num_classes);

}  // namespace foresight
