#include "foresight/studies/ssc_dataset_gen.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "foresight/common/atomic_file.h"
#include "foresight/common/check.h"
#include "foresight/common/random.h"
#include "foresight/inference/ssc_encoder.h"
#include "foresight/inference/ssc_evaluation.h"
#include "foresight/io/scene_io.h"
#include "foresight/sim/rgbd_camera.h"
#include "foresight/io/ssc_dataset_io.h"

namespace foresight {

void SscDatasetSpec::validate() const {
  config.validate();
  viewpoints.validate("viewpoints");
  requireInRange("dataset.scenes", scenes, 1, 100000);
  requireInRange("dataset.frames_per_scene", frames_per_scene, 1, 100000);
  requireInRange("dataset.val_fraction", val_fraction, 0.0, 0.5);
  requireInRange("dataset.test_fraction", test_fraction, 0.0, 0.5);
  if (presets.empty()) throwInvalid("dataset.presets", "at least one preset is needed");
  if (!size_scales.empty() && size_scales.size() != presets.size()) {
    throwInvalid("dataset.size_scales", "one scale per preset entry (" +
                                            std::to_string(presets.size()) + "), or none");
  }
  for (double s : size_scales) {
    HouseGeneratorConfig g = config.scene.generator;
    g.size_scale = s;
    g.validate("dataset.size_scales");
  }
}

std::string sscSplitOf(int index, int count, double val_fraction, double test_fraction) {
  auto share = [&](double f) {
    if (f <= 0.0) return 0;
    return std::max(count >= 3 ? 1 : 0, int(std::lround(f * count)));
  };
  const int test = share(test_fraction);
  const int val = share(val_fraction);
  if (index >= count - test) return "test";
  if (index >= count - test - val) return "val";
  return "train";
}

SscDatasetManifest generateSscDataset(const SscDatasetSpec& spec,
                                      const std::filesystem::path& out_dir,
                                      const std::function<void(const std::string&)>& progress) {
  spec.validate();
  ensureDirectory(out_dir);
  const ForesightConfig& cfg = spec.config;
  const double voxel = cfg.ground_truth.voxel_size_m;
  SscDatasetManifest manifest;
  manifest.seed = spec.seed;
  manifest.frames_per_scene = spec.frames_per_scene;
  manifest.voxel_size_m = voxel;
  manifest.grid_encoder = cfg.ssc.predictor.grid_encoder;
  manifest.config_yaml = configToYaml(cfg);
  manifest.with_depth = spec.with_depth;
  manifest.intrinsics = cfg.camera.intrinsics;
  manifest.encoder = cfg.ssc.predictor.encoder;
  manifest.viewpoints = {{"min_height_m", spec.viewpoints.min_height_m},
                         {"max_height_m", spec.viewpoints.max_height_m},
                         {"clearance_m", spec.viewpoints.clearance_m},
                         {"tilt_sigma_deg", spec.viewpoints.tilt_sigma_deg},
                         {"doorway_fraction", spec.viewpoints.doorway_fraction},
                         {"doorway_reach_m", spec.viewpoints.doorway_reach_m}};
  for (int i = 0; i < spec.scenes; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    SceneSourceConfig source = cfg.scene;
    source.file.clear();
    source.seed = spec.seed + uint64_t(i);
    const size_t entry_index = size_t(i) % spec.presets.size();
    source.generator.preset = spec.presets[entry_index];
    if (!spec.size_scales.empty()) source.generator.size_scale = spec.size_scales[entry_index];
    const Scene scene = resolveScene(source);
    const GroundTruth gt = computeGroundTruth(scene, cfg.ground_truth);
    const RgbdCamera camera(scene, cfg.camera);
    const std::vector<Transform> poses =
        sampleViewpoints(scene, gt, cfg.camera.T_B_C, spec.frames_per_scene,
                         hash64(spec.seed, source.seed), spec.viewpoints);
    std::vector<SscSample> samples;
    int64_t surface = 0, known = 0;
    for (int f = 0; f < spec.frames_per_scene; ++f) {
      const RgbdFrame frame =
          camera.render(poses[size_t(f)], hash64(cfg.seed, source.seed), uint64_t(f));
      // Every input is encoded from the depth as stored, so stored depth re-encodes exactly.
      const DepthImage depth = quantizeSscDepth(frame.depth);
      SscSample s;
      s.scene_seed = source.seed;
      s.frame = f;
      s.T_W_C = frame.T_W_C;
      s.volume = placeSscVolume(frame.T_W_C, cfg.ssc.predictor.placement, voxel);
      s.grid = encodeSscGrid(depth, cfg.camera.intrinsics, frame.T_W_C, s.volume,
                             cfg.ssc.predictor.grid_encoder);
      s.labels = coarseLabelsFromGroundTruth(s.volume, gt);
      s.eval_mask = coarseEvaluationMasks(encodeSscFrame(depth, cfg.camera.intrinsics,
                                                         frame.T_W_C, s.volume,
                                                         cfg.ssc.predictor.encoder)
                                              .tsdf)
                        .nonempty;
      for (size_t v = 0; v < s.grid.size(); ++v) {
        surface += s.grid[v] == kGridSurface;
        known += s.labels[v] != kUnknownLabel;
      }
      if (spec.with_depth) s.depth = depth;
      samples.push_back(std::move(s));
    }
    SscDatasetScene entry;
    entry.seed = source.seed;
    entry.preset = std::string(housePresetName(source.generator.preset));
    entry.size_scale = source.generator.size_scale;
    entry.split = sscSplitOf(i, spec.scenes, spec.val_fraction, spec.test_fraction);
    std::ostringstream name;
    name << "scene_" << source.seed << ".fssd";
    entry.file = name.str();
    entry.samples = int(samples.size());
    entry.crc32 = writeSscShard(out_dir / entry.file, samples);
    manifest.scenes.push_back(entry);
    if (progress) {
      std::ostringstream line;
      line << "scene " << (i + 1) << "/" << spec.scenes << " (seed " << source.seed << ", "
           << entry.preset << " x" << entry.size_scale << ", " << entry.split << "): " << samples.size() << " frames, "
           << surface / int64_t(samples.size()) << " surface and " << known / int64_t(samples.size())
           << " labelled voxels per frame, "
           << std::lround(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                              .count())
           << " s";
      progress(line.str());
    }
  }
  writeSscManifest(out_dir, manifest);
  return manifest;
}

}  // namespace foresight
