// foresight dataset: SSC training frames from generated houses; and
// foresight train: UNet2d trained (or PALNet fine-tuned) on such a dataset, with checkpoints, resume and a manifest.
#include <cmath>
#include <cstdio>

#include "commands.h"
#include "common_options.h"
#include "foresight/common/atomic_file.h"
#include "foresight/studies/ssc_dataset_gen.h"
#include "foresight/studies/train_config.h"

namespace foresight::cli {
void registerLearnCommands(CLI::App& app, Action* run) {
  {
    auto* cmd = app.add_subcommand(
        "dataset", "render, encode and label SSC training frames from generated houses");
    auto opts = std::make_shared<ConfigOptions>();
    auto spec = std::make_shared<SscDatasetSpec>();
    auto presets = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    addConfigOptions(cmd, opts.get());
    cmd->add_option("--scenes", spec->scenes, "houses, seeds seed .. seed + N - 1")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--frames-per-scene", spec->frames_per_scene, "viewpoints per house")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--seed", spec->seed, "first scene seed, and seed of the viewpoints")
        ->check(kNonNegativeInteger);
    cmd->add_option("--val-fraction", spec->val_fraction, "share of houses for validation")
        ->check(CLI::Range(0.0, 0.5));
    cmd->add_option("--test-fraction", spec->test_fraction, "share of houses for test")
        ->check(CLI::Range(0.0, 0.5));
    cmd->add_option("--presets", *presets,
                    "generator presets cycled over the houses, each as PRESET or PRESET:SCALE "
                    "(footprint scale; default: --size-scale or the config's) (default: "
                    "apartment house office)");
    addViewpointOptions(cmd, &spec->viewpoints);
    cmd->add_flag("--with-depth", spec->with_depth,
                  "also store each frame's depth image (needed to train or score PALNet)");
    cmd->add_option("--out", *out, "output folder (shards + manifest.json)")->required();
    cmd->callback([=] {
      *run = [=] {
        SscDatasetSpec s = *spec;
        s.config = resolveConfig(*opts);
        if (!presets->empty()) {
          s.presets.clear();
          std::vector<double> scales;
          bool any_scale = false;
          for (const std::string& entry : *presets) {
            const size_t colon = entry.find(':');
            const std::string p = entry.substr(0, colon);
            const auto preset = parseHousePreset(p);
            if (!preset) {
              throw std::invalid_argument("--presets: '" + p +
                                          "' is not a preset; allowed: " + enumNameList(kHousePresetNames));
            }
            s.presets.push_back(*preset);
            double scale = s.config.scene.generator.size_scale;
            if (colon != std::string::npos) {
              const std::string text = entry.substr(colon + 1);
              size_t used = 0;
              try {
                scale = std::stod(text, &used);
              } catch (const std::exception&) {
                used = 0;
              }
              if (used == 0 || used != text.size() || !std::isfinite(scale)) {
                throw std::invalid_argument("--presets: '" + entry +
                                            "': the scale after ':' must be a number");
              }
              any_scale = true;
            }
            scales.push_back(scale);
          }
          if (any_scale) s.size_scales = scales;
        }
        const SscDatasetManifest m = generateSscDataset(s, *out, printLine);
        std::printf("wrote %s/manifest.json: %d train, %d val, %d test frames\n", out->c_str(),
                    m.samples("train"), m.samples("val"), m.samples("test"));
      };
    });
  }
  {
    auto* cmd = app.add_subcommand("train", "train UNet2d (or fine-tune PALNet) on a dataset from `foresight dataset`");
    auto config = std::make_shared<std::string>("config/train/unet2d.yaml");
    auto data = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto exported = std::make_shared<std::string>();
    auto resume = std::make_shared<bool>(false);
    auto epochs = std::make_shared<std::optional<int>>();
    auto threads = std::make_shared<std::optional<int>>();
    auto init = std::make_shared<std::optional<std::string>>();
    cmd->add_option("--config", *config, "training config (YAML, `train:` section)");
    cmd->add_option("--init-weights", *init,
                    "override train.init_weights (a weight file to start from, e.g. PALNet's)");
    cmd->add_option("--data", *data, "dataset folder")->required();
    cmd->add_option("--out", *out, "run folder (checkpoint.pt, best.pt, log.csv, manifest.json)")
        ->required();
    cmd->add_flag("--resume", *resume, "continue from the run folder's checkpoint.pt");
    cmd->add_option("--export", *exported,
                    "also copy the best weights here, with the manifest beside them (.json)");
    cmd->add_option("--epochs", *epochs, "override train.epochs")->check(CLI::Range(1, 100000));
    cmd->add_option("--threads", *threads, "override train.num_threads")
        ->check(CLI::Range(1, 256));
    cmd->callback([=] {
      *run = [=] {
        SscTrainConfig c = loadTrainConfig(*config);
        if (*epochs) c.epochs = **epochs;
        if (*threads) c.num_threads = **threads;
        if (*init) c.init_weights = **init;
        c.validate("train");
        const TrainRunResult r = runTraining(c, *data, *out, *resume, *exported, printLine);
        std::printf(
            "best epoch %d: validation SC IoU %.1f, mIoU %.1f; test SC IoU %.1f, mIoU %.1f "
            "(%.1f ms/frame)\nwrote %s/{best.pt,last.pt,checkpoint.pt,log.csv,manifest.json}\n",
            r.training.best_epoch, 100 * r.training.best_validation.sc_iou,
            100 * r.training.best_validation.miou, 100 * r.test.sc_iou, 100 * r.test.miou,
            r.test_ms_per_frame, out->c_str());
      };
    });
  }
}

}  // namespace foresight::cli
