#include "foresight/io/training_run_folder.h"

#include <stdexcept>

#include "foresight/common/atomic_file.h"

namespace foresight {

TrainingRunFolder::TrainingRunFolder(std::filesystem::path dir) : dir_(std::move(dir)) {
  ensureDirectory(dir_);
}

std::optional<std::string> TrainingRunFolder::readCheckpoint() const {
  const std::filesystem::path file = dir_ / "checkpoint.pt";
  if (!std::filesystem::exists(file)) return std::nullopt;
  try {
    return readFile(file);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
}

void TrainingRunFolder::writeCheckpoint(const std::string& bytes) {
  writeFileAtomic(dir_ / "checkpoint.pt", bytes);
}

void TrainingRunFolder::writeWeights(const std::string& name, const std::string& bytes) {
  writeFileAtomic(dir_ / name, bytes);
}

void TrainingRunFolder::writeLog(const std::string& csv) { writeFileAtomic(dir_ / "log.csv", csv); }

SscTrainResult trainSceneCompletion(const SscTrainConfig& config, const SscDataset& train,
                                    const SscDataset& val, const std::filesystem::path& out_dir,
                                    bool resume,
                                    const std::function<void(const std::string&)>& progress) {
  TrainingRunFolder folder(out_dir);
  return trainSceneCompletion(config, train, val, folder, resume, progress);
}

}  // namespace foresight
