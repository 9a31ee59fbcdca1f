#pragma once
/// `foresight train`: its YAML config (config/train/*.yaml) and the whole run — dataset in,
/// trained UNet2d or fine-tuned PALNet, test-split scores and a model manifest out.
#include <filesystem>
#include <functional>
#include <string>

#include "foresight/inference/ssc_training.h"

namespace foresight {

/// Reads a training config: the fields of SscTrainConfig under `train:`. Unknown keys, wrong
/// types and out-of-range values throw std::invalid_argument naming the file and field.
SscTrainConfig parseTrainConfig(const std::string& yaml_text, const std::string& source);
SscTrainConfig loadTrainConfig(const std::filesystem::path& path);
std::string trainConfigToYaml(const SscTrainConfig& config);

struct TrainRunResult {
  SscTrainResult training;
  SscScores test;  ///< best weights on the test split (NaN scores when it is empty)
  double test_ms_per_frame = 0;
  std::string manifest_json;  ///< also written to out_dir/manifest.json
};

/// Loads the dataset's train/val/test splits, trains (trainSceneCompletion), scores the best
/// weights on the test split and writes out_dir/manifest.json: dataset seeds and sizes, the
/// training config, epochs, git revision, class weights, validation and test metrics. With
/// `export_weights` non-empty, the best weights are copied there and the manifest beside them
/// (same name, .json).
TrainRunResult runTraining(const SscTrainConfig& config, const std::filesystem::path& data_dir,
                           const std::filesystem::path& out_dir, bool resume,
                           const std::filesystem::path& export_weights,
                           const std::function<void(const std::string&)>& progress);

}  // namespace foresight
