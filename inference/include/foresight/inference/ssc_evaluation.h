#pragma once
/// Scene-completion metrics (thesis §4.4.1, DESIGN.md §7): SC precision/recall/IoU (occupied vs
/// empty) and SSC per-class IoU / mIoU over the 11 object classes, on the evaluated voxels.
#include <array>
#include <cstdint>
#include <vector>

#include "foresight/common/semantic_class.h"
#include "foresight/inference/scene_completion_model.h"
#include "foresight/inference/ssc_dataset.h"
#include "foresight/inference/ssc_volume.h"
#include "foresight/scenes/ground_truth.h"

namespace foresight {

/// Ground-truth class of every coarse voxel (tensor order): an explorable occupied voxel
/// carries its object's class, an explorable free voxel is empty (0), everything else — outside
/// the scene box, outside the house, buried inside walls or solid objects — is kUnknownLabel
/// (255, ignored), like the NYU labels outside the room.
std::vector<uint8_t> coarseLabelsFromGroundTruth(const SscVolume& volume, const GroundTruth& gt);

/// True/false positives and false negatives, accumulated over voxels and frames.
struct SscConfusion {
  int64_t evaluated = 0;  ///< voxels in the mask with a known label
  int64_t sc_tp = 0, sc_fp = 0, sc_fn = 0;
  std::array<int64_t, kNumSemanticClasses> tp{}, fp{}, fn{}, truth{};

  /// Adds the voxels where mask != 0 and label != 255.
  void add(const std::vector<uint8_t>& predicted, const std::vector<uint8_t>& labels,
           const std::vector<uint8_t>& mask);
  void add(const SscConfusion& other);
};

/// Scores of one confusion. Undefined ratios (empty denominators) are NaN.
struct SscScores {
  double sc_precision = 0, sc_recall = 0, sc_iou = 0;
  /// Of the voxels predicted empty, the share that is empty: what a planner that trusts
  /// predicted-free space relies on.
  double free_precision = 0;
  /// Per class; NaN for classes absent from the truth.
  std::array<double, kNumSemanticClasses> class_iou{};
  /// Mean over the object classes 1..11 present in the truth (the reference's rule).
  double miou = 0;
  int classes_present = 0;
};
SscScores scoreSsc(const SscConfusion& c);

/// The most probable class of every coarse voxel of 12 × kSscCoarseCount logits ([class][voxel]).
std::vector<uint8_t> argmaxClasses(const std::vector<float>& logits);

/// Scores a model's argmax on the dataset's samples and their evaluation masks (what eval-ssc
/// scores). A grid-input model reads the stored grid code; a fine-TSDF model (PALNet) needs the
/// stored depth (manifest.with_depth, else std::invalid_argument) and is encoded with the
/// manifest's camera and encoder configuration.
SscConfusion evaluateOnSamples(SceneCompletionModel& model, const SscDataset& data);

/// The model input of one sample for `kind`: the grid code as stored, or the fine TSDF encoded
/// from the stored depth with the manifest's camera and encoder (requires manifest.with_depth).
SscInput sampleInput(const SscSample& sample, const SscDatasetManifest& manifest,
                     SscInputKind kind);

}  // namespace foresight
