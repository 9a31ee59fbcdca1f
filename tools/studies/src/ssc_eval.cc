#include "foresight/studies/ssc_eval.h"

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "foresight/common/random.h"
#include "foresight/common/semantic_class.h"
#include "foresight/common/atomic_file.h"
#include "foresight/inference/ssc_grid_encoder.h"
#include "foresight/io/scene_io.h"
#include "foresight/scenes/house_generator.h"
#include "foresight/sim/rgbd_camera.h"
#include "foresight/io/record_text.h"

namespace foresight {
namespace {

using io::fixed;

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

constexpr SscEvalRegion kRegions[kNumSscEvalRegions] = {
    SscEvalRegion::kEvaluated, SscEvalRegion::kOutOfView, SscEvalRegion::kVolume};

}  // namespace

const char* sscEvalRegionName(SscEvalRegion r) {
  switch (r) {
    case SscEvalRegion::kEvaluated: return "evaluated";
    case SscEvalRegion::kOutOfView: return "out_of_view";
    case SscEvalRegion::kVolume: return "volume";
  }
  return "?";
}

SscEvalResult runSscEvaluation(const SscEvalSpec& spec, const std::vector<SscEvalModel>& models,
                               const std::function<void(const std::string&)>& progress) {
  spec.config.validate();
  spec.viewpoints.validate("viewpoints");
  if (spec.scene_seeds.empty()) throw std::invalid_argument("eval-ssc: no scenes to evaluate");
  if (spec.frames_per_scene < 1) throw std::invalid_argument("eval-ssc: frames_per_scene < 1");
  if (models.empty()) throw std::invalid_argument("eval-ssc: no model to evaluate");
  std::vector<double> offsets = spec.forward_offsets;
  if (offsets.empty()) offsets.push_back(spec.config.ssc.predictor.placement.forward_offset_m);

  std::vector<std::unique_ptr<SceneCompletionModel>> nets;
  for (const SscEvalModel& m : models) nets.push_back(loadSceneCompletionModel(m.config));
  bool needs_grid = false;
  for (const auto& n : nets) needs_grid |= n->inputKind() == SscInputKind::kCoarseGrid;

  const ForesightConfig& cfg = spec.config;
  const double voxel = cfg.ground_truth.voxel_size_m;
  SscEvalResult result;
  int frame_counter = 0;
  const int total_frames = int(spec.scene_seeds.size()) * spec.frames_per_scene;
  for (uint64_t scene_seed : spec.scene_seeds) {
    SceneSourceConfig source = cfg.scene;
    source.seed = scene_seed;
    const Scene scene = resolveScene(source);
    const GroundTruth gt = computeGroundTruth(scene, cfg.ground_truth);
    const RgbdCamera camera(scene, cfg.camera);
    const std::vector<Transform> poses =
        sampleViewpoints(scene, gt, cfg.camera.T_B_C, spec.frames_per_scene,
                         hash64(spec.pose_seed, scene_seed), spec.viewpoints);
    for (int f = 0; f < spec.frames_per_scene; ++f) {
      ++frame_counter;
      const RgbdFrame frame = camera.render(poses[size_t(f)], hash64(cfg.seed, scene_seed), uint64_t(f));
      for (double offset : offsets) {
        SscPlacementConfig placement = cfg.ssc.predictor.placement;
        placement.forward_offset_m = offset;
        const SscVolume volume = placeSscVolume(frame.T_W_C, placement, voxel);
        // The fine TSDF always: the evaluated voxels are defined on it (the thesis's mask).
        const auto t0 = std::chrono::steady_clock::now();
        SscInput input = encodeSscFrame(frame.depth, cfg.camera.intrinsics, frame.T_W_C, volume,
                                        cfg.ssc.predictor.encoder);
        const double fine_ms = msSince(t0);
        double grid_ms = 0.0;
        if (needs_grid) {
          const auto tg = std::chrono::steady_clock::now();
          input.grid = encodeSscGrid(frame.depth, cfg.camera.intrinsics, frame.T_W_C, volume,
                                     cfg.ssc.predictor.grid_encoder);
          grid_ms = msSince(tg);
        }
        const std::vector<uint8_t> labels = coarseLabelsFromGroundTruth(volume, gt);
        const SscCoarseMasks masks = coarseEvaluationMasks(input.tsdf);
        std::vector<uint8_t> out_of_view =
            coarseViewMask(volume, cfg.camera.intrinsics, frame.T_W_C,
                           cfg.ssc.predictor.view_min_range_m, cfg.ssc.predictor.view_max_range_m);
        for (uint8_t& v : out_of_view) v = !v;
        const std::vector<uint8_t> everywhere(labels.size(), 1);
        const std::vector<uint8_t>* region_masks[kNumSscEvalRegions] = {&masks.nonempty,
                                                                        &out_of_view, &everywhere};
        for (size_t m = 0; m < nets.size(); ++m) {
          const double encode_ms =
              nets[m]->inputKind() == SscInputKind::kCoarseGrid ? grid_ms : fine_ms;
          const auto t1 = std::chrono::steady_clock::now();
          const std::vector<float> logits = nets[m]->predictLogits(input);
          const double forward_ms = msSince(t1);
          const std::vector<uint8_t> predicted = argmaxClasses(logits);
          const size_t first = result.frames.size();
          for (int k = 0; k < kNumSscEvalRegions; ++k) {
            SscFrameResult x;
            x.model = models[m].label;
            x.forward_offset_m = offset;
            x.region = kRegions[k];
            x.scene_seed = scene_seed;
            x.frame = f;
            x.confusion.add(predicted, labels, *region_masks[k]);
            x.scores = scoreSsc(x.confusion);
            x.encode_ms = encode_ms;
            x.forward_ms = forward_ms;
            result.frames.push_back(std::move(x));
          }
          const SscFrameResult& r = result.frames[first];  // the evaluated region
          std::ostringstream line;
          line << "frame " << frame_counter << "/" << total_frames << " (house " << scene_seed
               << ", view " << f << ") " << r.model << " offset " << offset << " m: SC IoU "
               << fixed(100 * r.scores.sc_iou, 1) << ", mIoU " << fixed(100 * r.scores.miou, 1)
               << " on " << r.confusion.evaluated << " voxels, encode " << fixed(encode_ms, 0)
               << " ms, forward " << fixed(forward_ms, 0) << " ms";
          if (progress) progress(line.str());
        }
      }
    }
  }
  for (const SscEvalRegion region : kRegions) {
    for (const SscEvalModel& m : models) {
      for (double offset : offsets) {
        SscEvalTotal t;
        t.model = m.label;
        t.forward_offset_m = offset;
        t.region = region;
        int iou_frames = 0, miou_frames = 0;
        std::vector<double> encode_ms, forward_ms;
        for (const SscFrameResult& r : result.frames) {
          if (r.model != m.label || r.forward_offset_m != offset || r.region != region) continue;
          ++t.frames;
          t.confusion.add(r.confusion);
          encode_ms.push_back(r.encode_ms);
          forward_ms.push_back(r.forward_ms);
          if (!std::isnan(r.scores.sc_iou)) t.mean_frame_sc_iou += r.scores.sc_iou, ++iou_frames;
          if (!std::isnan(r.scores.miou)) t.mean_frame_miou += r.scores.miou, ++miou_frames;
        }
        t.scores = scoreSsc(t.confusion);
        t.median_encode_ms = warmMedianMs(encode_ms);
        t.median_forward_ms = warmMedianMs(forward_ms);
        t.mean_frame_sc_iou = iou_frames ? t.mean_frame_sc_iou / iou_frames : std::nan("");
        t.mean_frame_miou = miou_frames ? t.mean_frame_miou / miou_frames : std::nan("");
        result.totals.push_back(std::move(t));
      }
    }
  }
  return result;
}

double warmMedianMs(std::vector<double> ms) {
  if (ms.empty()) return std::nan("");
  if (ms.size() > 1) ms.erase(ms.begin());
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

void writeSscEvalCsv(const std::filesystem::path& dir, const SscEvalResult& result) {
  ensureDirectory(dir);
  std::ostringstream f;
  f << "model,forward_offset_m,region,scene_seed,frame,evaluated_voxels,sc_precision,sc_recall,"
       "sc_iou,free_precision,miou,classes_present,encode_ms,forward_ms\n";
  for (const SscFrameResult& r : result.frames) {
    f << r.model << ',' << r.forward_offset_m << ',' << sscEvalRegionName(r.region) << ','
      << r.scene_seed << ',' << r.frame << ',' << r.confusion.evaluated << ','
      << fixed(r.scores.sc_precision, 6) << ',' << fixed(r.scores.sc_recall, 6) << ','
      << fixed(r.scores.sc_iou, 6) << ',' << fixed(r.scores.free_precision, 6) << ','
      << fixed(r.scores.miou, 6) << ',' << r.scores.classes_present << ',' << fixed(r.encode_ms, 2)
      << ',' << fixed(r.forward_ms, 2) << '\n';
  }
  writeFileAtomic(dir / "frames.csv", f.str());
  std::ostringstream s;
  s << "model,forward_offset_m,region,frames,evaluated_voxels,sc_precision,sc_recall,sc_iou,"
       "free_precision,miou,mean_frame_sc_iou,mean_frame_miou,median_encode_ms,median_forward_ms";
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    s << ",iou_" << semanticClassName(SemanticClass(c));
  }
  s << '\n';
  for (const SscEvalTotal& t : result.totals) {
    s << t.model << ',' << t.forward_offset_m << ',' << sscEvalRegionName(t.region) << ','
      << t.frames << ',' << t.confusion.evaluated << ',' << fixed(t.scores.sc_precision, 6) << ','
      << fixed(t.scores.sc_recall, 6) << ',' << fixed(t.scores.sc_iou, 6) << ','
      << fixed(t.scores.free_precision, 6) << ',' << fixed(t.scores.miou, 6) << ','
      << fixed(t.mean_frame_sc_iou, 6) << ',' << fixed(t.mean_frame_miou, 6) << ','
      << fixed(t.median_encode_ms, 2) << ',' << fixed(t.median_forward_ms, 2);
    for (double v : t.scores.class_iou) s << ',' << fixed(v, 6);
    s << '\n';
  }
  writeFileAtomic(dir / "summary.csv", s.str());
}

std::string formatSscEvalTable(const SscEvalResult& result) {
  std::ostringstream s;
  s << "Regions: evaluated = the thesis's voxels (occluded or surface, in view); out_of_view = in "
       "the volume, outside the camera's view (what whole-volume fusion adds); volume = all. "
       "Free precision: of the voxels predicted empty, the share that is empty.\n\n";
  s << "| model | offset m | region | frames | voxels | SC precision | SC recall | SC IoU | free "
       "precision | mIoU | frame-mean SC IoU | frame-mean mIoU | encode ms (median, warm) | "
       "forward ms (median, warm) |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SscEvalTotal& t : result.totals) {
    s << "| " << t.model << " | " << fixed(t.forward_offset_m, 2) << " | "
      << sscEvalRegionName(t.region) << " | " << t.frames << " | " << t.confusion.evaluated << " | "
      << fixed(100 * t.scores.sc_precision, 1) << " | " << fixed(100 * t.scores.sc_recall, 1)
      << " | " << fixed(100 * t.scores.sc_iou, 1) << " | " << fixed(100 * t.scores.free_precision, 1)
      << " | " << fixed(100 * t.scores.miou, 1) << " | "
      << fixed(100 * t.mean_frame_sc_iou, 1) << " | " << fixed(100 * t.mean_frame_miou, 1) << " | "
      << fixed(t.median_encode_ms, 0) << " | " << fixed(t.median_forward_ms, 0) << " |\n";
  }
  s << "\nPer-class IoU (%, summed over frames; nan = class absent):\n\n| model | offset m | region |";
  for (int c = 1; c < kNumSemanticClasses; ++c) s << ' ' << semanticClassName(SemanticClass(c)) << " |";
  s << "\n|---|---|---|";
  for (int c = 1; c < kNumSemanticClasses; ++c) s << "---|";
  s << '\n';
  for (const SscEvalTotal& t : result.totals) {
    s << "| " << t.model << " | " << fixed(t.forward_offset_m, 2) << " | " << sscEvalRegionName(t.region) << " |";
    for (int c = 1; c < kNumSemanticClasses; ++c) s << ' ' << fixed(100 * t.scores.class_iou[size_t(c)], 1) << " |";
    s << '\n';
  }
  return s.str();
}

}  // namespace foresight
