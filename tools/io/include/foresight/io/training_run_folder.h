#pragma once
/// A training run's folder: checkpoint.pt, best.pt, last.pt and log.csv, each written atomically
/// (the checkpoint beside its target and renamed, so an interruption leaves the previous one).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "foresight/inference/ssc_training.h"

namespace foresight {

class TrainingRunFolder final : public TrainingRunStore {
 public:
  /// Creates `dir` if needed.
  explicit TrainingRunFolder(std::filesystem::path dir);

  std::optional<std::string> readCheckpoint() const override;
  void writeCheckpoint(const std::string& bytes) override;
  void writeWeights(const std::string& name, const std::string& bytes) override;
  void writeLog(const std::string& csv) override;
  std::string describe(const std::string& name) const override { return (dir_ / name).string(); }

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

/// trainSceneCompletion into the folder `out_dir` (see TrainingRunStore for what it holds).
SscTrainResult trainSceneCompletion(const SscTrainConfig& config, const SscDataset& train,
                                    const SscDataset& val, const std::filesystem::path& out_dir,
                                    bool resume,
                                    const std::function<void(const std::string&)>& progress);

}  // namespace foresight
