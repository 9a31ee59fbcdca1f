// foresight eval-ssc: scene-completion networks scored against ground truth; and
// foresight bench ssc: encoder and network time per frame on 1 and 2 threads.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "commands.h"
#include "foresight/inference/distance_transform.h"
#include "foresight/inference/ssc_grid_encoder.h"
#include "common_options.h"
#include "foresight/common/atomic_file.h"
#include "foresight/studies/fusion_study.h"
#include "foresight/io/scene_io.h"
#include "foresight/studies/ssc_eval.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight::cli {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void registerSscCommands(CLI::App& app, Action* run) {
  {
    auto* cmd = app.add_subcommand(
        "eval-ssc", "score scene-completion networks on frames from generated houses");
    auto opts = std::make_shared<ConfigOptions>();
    auto models = std::make_shared<ModelOptions>();
    auto scenes = std::make_shared<int>(3);
    auto frames = std::make_shared<int>(4);
    auto pose_seed = std::make_shared<uint64_t>(1);
    auto offsets = std::make_shared<std::vector<double>>();
    auto viewpoints = std::make_shared<ViewpointSamplerConfig>();
    auto out = std::make_shared<std::string>();
    addConfigOptions(cmd, opts.get());
    addModelOptions(cmd, models.get());
    addViewpointOptions(cmd, viewpoints.get());
    cmd->add_option("--scenes", *scenes, "houses, seeds scene-seed .. scene-seed + N - 1")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--frames-per-scene", *frames, "viewpoints per house")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--pose-seed", *pose_seed, "seed of the viewpoints")
        ->check(kNonNegativeInteger);
    cmd->add_option("--forward-offset", *offsets,
                    "volume placements to compare (ssc.placement.forward_offset_m), repeatable");
    cmd->add_option("--out", *out, "output folder (frames.csv, summary.csv, summary.md)")
        ->required();
    cmd->callback([=] {
      *run = [=] {
        SscEvalSpec spec;
        spec.config = resolveConfig(*opts);
        for (int i = 0; i < *scenes; ++i) spec.scene_seeds.push_back(spec.config.scene.seed + uint64_t(i));
        spec.frames_per_scene = *frames;
        spec.pose_seed = *pose_seed;
        spec.viewpoints = *viewpoints;
        spec.viewpoints.validate("viewpoints");
        spec.forward_offsets = *offsets;
        for (double o : spec.forward_offsets) {
          SscPlacementConfig p;
          p.forward_offset_m = o;
          p.validate("--forward-offset");
        }
        const std::vector<SscEvalModel> m = resolveModels(*models, spec.config, true);
        const SscEvalResult r = runSscEvaluation(
            spec, m, printLine);
        const std::string table = formatSscEvalTable(r);
        writeSscEvalCsv(*out, r);
        writeFileAtomic(std::filesystem::path(*out) / "summary.md", table);
        writeFileAtomic(std::filesystem::path(*out) / "config.yaml", configToYaml(spec.config));
        std::printf("\n%s\nwrote %s/{frames.csv,summary.csv,summary.md,config.yaml}\n",
                    table.c_str(), out->c_str());
      };
    });
  }
  {
    auto* cmd = app.add_subcommand(
        "fusion-study", "fly a scripted tour, fuse completions with every strategy, compare maps");
    auto opts = std::make_shared<ConfigOptions>();
    auto models = std::make_shared<ModelOptions>();
    auto strategies = std::make_shared<std::vector<std::string>>();
    auto period = std::make_shared<double>(10.0);
    auto max_duration = std::make_shared<double>(0.0);
    auto out = std::make_shared<std::string>();
    addConfigOptions(cmd, opts.get());
    addModelOptions(cmd, models.get());
    cmd->add_option("--strategy", *strategies,
                    "fusion strategies to compare (repeatable; default all five)");
    cmd->add_option("--sample-period", *period, "simulated seconds between metric samples")
        ->check(CLI::Range(0.1, 3600.0));
    cmd->add_option("--max-duration", *max_duration, "stop the tour after this many seconds")
        ->check(CLI::Range(0.0, 36000.0));
    cmd->add_option("--out", *out, "output folder")->required();
    cmd->callback([=] {
      *run = [=] {
        FusionStudySpec spec;
        spec.config = resolveConfig(*opts);
        if (!models->models.empty() || models->threads) {
          const std::vector<SscEvalModel> m = resolveModels(*models, spec.config, false);
          if (m.size() != 1) throw std::invalid_argument("--model: the fusion study runs one model");
          spec.config.ssc.network = m.front().config;
        }
        if (!strategies->empty()) {
          spec.strategies.clear();
          for (const std::string& n : *strategies) spec.strategies.push_back(parseFusionStrategy(n, "--strategy"));
        }
        spec.sample_period_s = *period;
        spec.max_duration_s = *max_duration;
        const FusionStudySummary s = runFusionStudy(
            spec, *out, printLine);
        std::printf("\n%s\n%.1f s simulated in %.1f s wall (%d frames, %d completions, %d "
                    "collisions); wrote %s/{summary.md,metrics.csv,metrics.png,*.png,config.yaml}\n",
                    formatFusionStudyTable(s).c_str(), s.duration_s, s.wall_s, s.frames, s.ssc_runs,
                    s.collisions, out->c_str());
      };
    });
  }
  CLI::App* bench = app.get_subcommand("bench");
  auto* cmd = bench->add_subcommand("ssc", "SSC encoder and network time per frame");
  auto opts = std::make_shared<ConfigOptions>();
  auto models = std::make_shared<ModelOptions>();
  auto frames = std::make_shared<int>(3);
  addConfigOptions(cmd, opts.get());
  addModelOptions(cmd, models.get());
  cmd->add_option("--frames", *frames, "frames timed per setting (median reported)")
      ->check(CLI::Range(1, 1000));
  cmd->callback([=] {
    *run = [=] {
      const ForesightConfig c = resolveConfig(*opts);
      // The networks are resolved first: a bad --model or --weights fails before any timing.
      std::vector<SscEvalModel> m;
      if (!models->models.empty() || c.ssc.network.enabled()) m = resolveModels(*models, c, true);
      const Scene scene = resolveScene(c.scene);
      const GroundTruth gt = computeGroundTruth(scene, c.ground_truth);
      const RgbdCamera camera(scene, c.camera);
      const auto poses = sampleViewpoints(scene, gt, c.camera.T_B_C, *frames, c.seed,
                                          ViewpointSamplerConfig{});
      std::vector<RgbdFrame> shots;
      for (size_t i = 0; i < poses.size(); ++i) shots.push_back(camera.render(poses[i], c.seed, i));
      std::printf("scene '%s', %d frames of %dx%d, median per frame\n\n", scene.name.c_str(),
                  *frames, c.camera.intrinsics.width, c.camera.intrinsics.height);
      std::printf("| stage | threads | ms/frame |\n|---|---|---|\n");
      std::vector<SscInput> inputs;
      for (int threads : {1, 2}) {
        SscEncoderConfig e = c.ssc.predictor.encoder;
        e.num_threads = threads;
        std::vector<double> ms;
        inputs.clear();
        for (const RgbdFrame& f : shots) {
          const SscVolume vol = placeSscVolume(f.T_W_C, c.ssc.predictor.placement,
                                               c.ground_truth.voxel_size_m);
          const auto t0 = std::chrono::steady_clock::now();
          inputs.push_back(encodeSscFrame(f.depth, c.camera.intrinsics, f.T_W_C, vol, e));
          ms.push_back(msSince(t0));
        }
        std::printf("| encode (flipped TSDF + pixel index) | %d | %.1f |\n", threads, median(ms));
        // Its distance-transform stage alone, on the same surfaces.
        std::vector<double> dt_ms;
        for (const SscInput& in : inputs) {
          std::vector<uint8_t> surface(in.tsdf.size());
          for (size_t i = 0; i < surface.size(); ++i) surface[i] = in.tsdf[i] == kSscSurface;
          const double r = std::round(e.margin_m / in.volume.fineVoxelM());
          const auto t0 = std::chrono::steady_clock::now();
          squaredDistanceTransform(surface, kSscFineDims, float(r * r), threads);
          dt_ms.push_back(msSince(t0));
        }
        std::printf("| of which: distance transform | %d | %.1f |\n", threads, median(dt_ms));
        SscGridEncoderConfig g = c.ssc.predictor.grid_encoder;
        g.num_threads = threads;
        std::vector<double> grid_ms;
        for (size_t i = 0; i < inputs.size(); ++i) {
          const auto t0 = std::chrono::steady_clock::now();
          inputs[i].grid = encodeSscGrid(shots[i].depth, c.camera.intrinsics, shots[i].T_W_C,
                                         inputs[i].volume, g);
          grid_ms.push_back(msSince(t0));
        }
        std::printf("| encode grid (UNet2d input) | %d | %.1f |\n", threads, median(grid_ms));
      }
      for (const SscEvalModel& model : m) {
        for (int threads : {1, 2}) {
          SceneCompletionModelConfig mc = model.config;
          mc.num_threads = threads;
          auto net = loadSceneCompletionModel(mc);
          net->predictLogits(inputs.front());  // warm-up: first-call allocations
          std::vector<double> ms;
          for (const SscInput& in : inputs) {
            const auto t0 = std::chrono::steady_clock::now();
            net->predictLogits(in);
            ms.push_back(msSince(t0));
          }
          std::printf("| forward %s | %d | %.1f |\n", model.label.c_str(), threads, median(ms));
        }
      }
      if (m.empty()) {
        std::printf("\n(no network timed: pass --model unet2d|palnet --weights FILE)\n");
      }
    };
  });
}

}  // namespace foresight::cli
