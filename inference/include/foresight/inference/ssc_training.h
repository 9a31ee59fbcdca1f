#pragma once
/// `foresight train` (DESIGN.md §9): UNet2d trained, or the thesis PALNet fine-tuned, in libtorch
/// on an SSC dataset with weighted cross-entropy, Adam or SGD with step decay, seeded; a
/// checkpoint after every epoch, resume, validation IoU/mIoU per epoch and the best epoch's
/// weights by validation mIoU. One loop for both networks.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foresight/inference/ssc_dataset.h"
#include "foresight/inference/ssc_evaluation.h"

namespace foresight {

struct SscTrainConfig {
  /// unet2d, or palnet (its inputs are encoded from the dataset's stored depth images, one
  /// sample per forward pass; a batch's gradients are summed over its passes).
  std::string model = "unet2d";
  /// UNet2d base width (channels of the full-resolution layers); unused by palnet.
  int width = 32;
  std::string optimizer = "adam";  ///< adam | sgd
  double learning_rate = 2e-3;
  double momentum = 0.9;           ///< sgd only
  double weight_decay = 1e-4;
  int epochs = 16;
  int batch_size = 8;
  /// Step decay: the rate is multiplied by lr_gamma every lr_step_epochs epochs.
  int lr_step_epochs = 6;
  double lr_gamma = 0.3;
  /// Cross-entropy weight of the empty class; object classes weigh sqrt(median / frequency)
  /// of the training labels when frequency_weighting, clipped to [0.5, 4], else 1.
  double empty_weight = 0.3;
  bool frequency_weighting = true;
  /// Mirror each sample along the lateral axis c with probability 1/2 (seeded); unet2d only.
  bool mirror_augmentation = true;
  uint64_t seed = 1;
  int num_threads = 2;
  /// Weights to start from (a UNet2d file of the same width, or a PALNet file such as the
  /// thesis's NYU weights to fine-tune); empty = seeded initialisation.
  std::string init_weights;
  /// Training-loss line every this many steps (0: once per epoch).
  int log_every_steps = 50;

  void validate(const std::string& prefix) const;
};

struct SscTrainEpoch {
  int epoch = 0;  ///< 1-based
  double learning_rate = 0;
  double train_loss = 0;  ///< mean over the epoch's steps
  SscScores validation;
  double wall_s = 0;
};

struct SscTrainResult {
  std::vector<SscTrainEpoch> epochs;  ///< all epochs, including those of a resumed run
  int best_epoch = 0;
  SscScores best_validation;
  std::array<double, kNumSemanticClasses> class_weights{};
};

/// Where a training run keeps its files. Core libraries do no file I/O: tools/io implements this
/// over a run folder (TrainingRunFolder).
class TrainingRunStore {
 public:
  virtual ~TrainingRunStore() = default;
  /// The last checkpoint's bytes, or nothing when the run has none.
  virtual std::optional<std::string> readCheckpoint() const = 0;
  /// Replaces the checkpoint so that an interruption leaves the previous one whole.
  virtual void writeCheckpoint(const std::string& bytes) = 0;
  /// A weight file of the network ("best.pt", "last.pt").
  virtual void writeWeights(const std::string& name, const std::string& bytes) = 0;
  /// log.csv's text.
  virtual void writeLog(const std::string& csv) = 0;
  /// How messages name the run's file `name` (its path).
  virtual std::string describe(const std::string& name) const = 0;
};

/// Trains on `train`, validates on `val` after every epoch and writes into `store`:
/// checkpoint.pt (model, optimizer, epoch and history, after every epoch, atomically),
/// best.pt (the network's weights of the best validation mIoU, a file `ssc.weights` loads), last.pt and log.csv. With `resume`,
/// continues from the store's checkpoint.pt (same config and data required, the epoch count may
/// grow); the result equals an uninterrupted run's. Throws std::invalid_argument for an empty split, a config that differs
/// from the checkpoint's, or an unreadable init or checkpoint file.
SscTrainResult trainSceneCompletion(const SscTrainConfig& config, const SscDataset& train,
                                    const SscDataset& val, TrainingRunStore& store, bool resume,
                                    const std::function<void(const std::string&)>& progress);

}  // namespace foresight
