#include "foresight/inference/ssc_evaluation.h"

#include <limits>

#include "foresight/common/check.h"

namespace foresight {

std::vector<uint8_t> coarseLabelsFromGroundTruth(const SscVolume& volume, const GroundTruth& gt) {
  FORESIGHT_CHECK(volume.alignedTo(gt.occupancy.voxel_size_m),
                  "SSC volume is not aligned with the ground-truth grid");
  std::vector<uint8_t> labels(size_t(kSscCoarseCount), kUnknownLabel);
  for (int64_t l = 0; l < kSscCoarseCount; ++l) {
    const Vec3i m = volume.mapVoxelOf(SscVolume::coarseFromIndex(l));
    switch (gt.explorableAt(m)) {
      case Explorable::kFree:
        labels[size_t(l)] = uint8_t(SemanticClass::kEmpty);
        break;
      case Explorable::kOccupied:
        labels[size_t(l)] = gt.occupancy.label[size_t(gt.occupancy.box.linear(m))];
        break;
      case Explorable::kNo:
        break;
    }
  }
  return labels;
}

void SscConfusion::add(const std::vector<uint8_t>& predicted, const std::vector<uint8_t>& labels,
                       const std::vector<uint8_t>& mask) {
  FORESIGHT_CHECK(predicted.size() == labels.size() && labels.size() == mask.size(),
                  "prediction, labels and mask differ in size");
  for (size_t i = 0; i < labels.size(); ++i) {
    if (!mask[i] || labels[i] == kUnknownLabel) continue;
    const int t = labels[i], p = predicted[i];
    FORESIGHT_CHECK(t < kNumSemanticClasses && p < kNumSemanticClasses, "class out of range");
    ++evaluated;
    ++truth[size_t(t)];
    if (t == p) {
      ++tp[size_t(t)];
    } else {
      ++fp[size_t(p)];
      ++fn[size_t(t)];
    }
    const bool to = t != 0, po = p != 0;
    sc_tp += to && po;
    sc_fp += !to && po;
    sc_fn += to && !po;
  }
}

void SscConfusion::add(const SscConfusion& o) {
  evaluated += o.evaluated;
  sc_tp += o.sc_tp;
  sc_fp += o.sc_fp;
  sc_fn += o.sc_fn;
  for (size_t c = 0; c < size_t(kNumSemanticClasses); ++c) {
    tp[c] += o.tp[c];
    fp[c] += o.fp[c];
    fn[c] += o.fn[c];
    truth[c] += o.truth[c];
  }
}

SscScores scoreSsc(const SscConfusion& c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto ratio = [&](int64_t num, int64_t den) { return den > 0 ? double(num) / double(den) : nan; };
  SscScores s;
  s.sc_precision = ratio(c.sc_tp, c.sc_tp + c.sc_fp);
  s.sc_recall = ratio(c.sc_tp, c.sc_tp + c.sc_fn);
  s.sc_iou = ratio(c.sc_tp, c.sc_tp + c.sc_fp + c.sc_fn);
  const int64_t true_empty = c.evaluated - c.sc_tp - c.sc_fp - c.sc_fn;
  s.free_precision = ratio(true_empty, true_empty + c.sc_fn);
  double sum = 0.0;
  for (size_t k = 0; k < size_t(kNumSemanticClasses); ++k) {
    s.class_iou[k] = c.truth[k] > 0 ? ratio(c.tp[k], c.tp[k] + c.fp[k] + c.fn[k]) : nan;
    if (k > 0 && c.truth[k] > 0) {
      sum += s.class_iou[k];
      ++s.classes_present;
    }
  }
  s.miou = s.classes_present > 0 ? sum / s.classes_present : nan;
  return s;
}

std::vector<uint8_t> argmaxClasses(const std::vector<float>& logits) {
  FORESIGHT_CHECK(int64_t(logits.size()) == kNumSemanticClasses * kSscCoarseCount,
                  "logits have the wrong size");
  std::vector<uint8_t> out(static_cast<size_t>(kSscCoarseCount));
  const size_t n = out.size();
  for (size_t i = 0; i < n; ++i) {
    int best = 0;
    for (int c = 1; c < kNumSemanticClasses; ++c) {
      if (logits[size_t(c) * n + i] > logits[size_t(best) * n + i]) best = c;
    }
    out[i] = uint8_t(best);
  }
  return out;
}

SscInput sampleInput(const SscSample& sample, const SscDatasetManifest& manifest,
                     SscInputKind kind) {
  if (kind == SscInputKind::kCoarseGrid) {
    return SscInput{sample.volume, 0, 0, {}, {}, {}, 0, sample.grid};
  }
  if (!manifest.with_depth || sample.depth.size() == 0) {
    throw std::invalid_argument(
        "the dataset stores no depth images, which PALNet's encoder needs (regenerate it with "
        "`foresight dataset --with-depth`)");
  }
  return encodeSscFrame(sample.depth, manifest.intrinsics, sample.T_W_C, sample.volume,
                        manifest.encoder);
}

SscConfusion evaluateOnSamples(SceneCompletionModel& model, const SscDataset& data) {
  SscConfusion total;
  for (const SscSample& s : data.samples) {
    const SscInput in = sampleInput(s, data.manifest, model.inputKind());
    total.add(argmaxClasses(model.predictLogits(in)), s.labels, s.eval_mask);
  }
  return total;
}

}  // namespace foresight
