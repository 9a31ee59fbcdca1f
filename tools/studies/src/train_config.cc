#include "foresight/studies/train_config.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "foresight/common/atomic_file.h"
#include "foresight/common/semantic_class.h"
#include "foresight/io/git_revision.h"
#include "foresight/io/yaml_archive.h"
#include "foresight/io/ssc_dataset_io.h"
#include "foresight/io/training_run_folder.h"

namespace foresight {

using io::YamlReader;

template <typename A>
void visitFields(A& a, SscTrainConfig& c) {
  a("model", &c.model);
  a("width", &c.width);
  a("optimizer", &c.optimizer);
  a("learning_rate", &c.learning_rate);
  a("momentum", &c.momentum);
  a("weight_decay", &c.weight_decay);
  a("epochs", &c.epochs);
  a("batch_size", &c.batch_size);
  a("lr_step_epochs", &c.lr_step_epochs);
  a("lr_gamma", &c.lr_gamma);
  a("empty_weight", &c.empty_weight);
  a("frequency_weighting", &c.frequency_weighting);
  a("mirror_augmentation", &c.mirror_augmentation);
  a("seed", &c.seed);
  a("num_threads", &c.num_threads);
  a("init_weights", &c.init_weights);
  a("log_every_steps", &c.log_every_steps);
}

namespace {

// A training file is one `train` mapping.
struct TrainFile {
  SscTrainConfig train;
};

template <typename A>
void visitFields(A& a, TrainFile& f) {
  a.section("train", &f.train);
}

}  // namespace

SscTrainConfig parseTrainConfig(const std::string& yaml_text, const std::string& source) {
  TrainFile f;
  io::readFields(YamlReader(io::parseYaml(yaml_text, source), source, ""), &f);
  try {
    f.train.validate("train");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return f.train;
}

SscTrainConfig loadTrainConfig(const std::filesystem::path& path) {
  SscTrainConfig c = parseTrainConfig(io::readConfigText(path), path.string());
  c.init_weights = io::resolveAgainst(path.parent_path(), c.init_weights);
  return c;
}

std::string trainConfigToYaml(const SscTrainConfig& c) { return io::writeFields(TrainFile{c}); }

namespace {

nlohmann::ordered_json scoresJson(const SscScores& s) {
  auto num = [](double v) { return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v); };
  nlohmann::ordered_json j;
  j["sc_precision"] = num(s.sc_precision);
  j["sc_recall"] = num(s.sc_recall);
  j["sc_iou"] = num(s.sc_iou);
  j["miou"] = num(s.miou);
  nlohmann::ordered_json c;
  for (int k = 1; k < kNumSemanticClasses; ++k) {
    c[std::string(semanticClassName(SemanticClass(k)))] = num(s.class_iou[size_t(k)]);
  }
  j["class_iou"] = c;
  return j;
}

}  // namespace

TrainRunResult runTraining(const SscTrainConfig& config, const std::filesystem::path& data_dir,
                           const std::filesystem::path& out_dir, bool resume,
                           const std::filesystem::path& export_weights,
                           const std::function<void(const std::string&)>& progress) {
  config.validate("train");
  const SscDataset train = loadSscDataset(data_dir, "train");
  const SscDataset val = loadSscDataset(data_dir, "val");
  const SscDataset test = loadSscDataset(data_dir, "test");
  if (progress) {
    progress("dataset " + data_dir.string() + ": " + std::to_string(train.samples.size()) +
             " train, " + std::to_string(val.samples.size()) + " val, " +
             std::to_string(test.samples.size()) + " test frames");
  }
  ensureDirectory(out_dir);
  writeFileAtomic(out_dir / "train.yaml", trainConfigToYaml(config));
  TrainRunResult r;
  r.training = trainSceneCompletion(config, train, val, out_dir, resume, progress);

  SceneCompletionModelConfig mc;
  mc.model = config.model;
  const std::filesystem::path best = out_dir / "best.pt";
  mc.weights = best.string();
  mc.num_threads = config.num_threads;
  const auto model = loadSceneCompletionModel(mc);
  const auto t0 = std::chrono::steady_clock::now();
  r.test = scoreSsc(evaluateOnSamples(*model, test));
  r.test_ms_per_frame =
      test.samples.empty()
          ? 0.0
          : std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
                double(test.samples.size());

  nlohmann::ordered_json j;
  j["model"] = config.model;
  j["weights"] = "best.pt";
  j["git_revision"] = gitRevision();
  const SscDatasetManifest& dm = train.manifest;
  nlohmann::ordered_json data;
  data["folder"] = data_dir.string();
  data["seed"] = dm.seed;
  data["frames_per_scene"] = dm.frames_per_scene;
  data["format_version"] = dm.format_version;
  data["grid_encoding_version"] = dm.grid_encoding_version;
  data["with_depth"] = dm.with_depth;
  for (const char* split : {"train", "val", "test"}) {
    nlohmann::ordered_json seeds = nlohmann::ordered_json::array();
    for (const SscDatasetScene& s : dm.scenes) {
      if (s.split == split) seeds.push_back(s.seed);
    }
    data[std::string(split) + "_scene_seeds"] = seeds;
    data[std::string(split) + "_frames"] = dm.samples(split);
  }
  data["config"] = dm.config_yaml;
  j["dataset"] = data;
  j["train_config"] = trainConfigToYaml(config);
  j["epochs"] = int(r.training.epochs.size());
  j["best_epoch"] = r.training.best_epoch;
  double wall = 0;
  for (const SscTrainEpoch& e : r.training.epochs) wall += e.wall_s;
  j["training_wall_s"] = wall;
  j["class_weights"] = r.training.class_weights;
  j["validation"] = scoresJson(r.training.best_validation);
  j["test"] = scoresJson(r.test);
  j["test_ms_per_frame"] = r.test_ms_per_frame;
  r.manifest_json = j.dump(2) + "\n";
  writeFileAtomic(out_dir / "manifest.json", r.manifest_json);
  if (!export_weights.empty()) {
    ensureDirectory(export_weights.parent_path().empty() ? "." : export_weights.parent_path());
    nlohmann::ordered_json e = j;
    e["weights"] = export_weights.filename().string();
    writeFileAtomic(export_weights, readFile(best));
    std::filesystem::path m = export_weights;
    m.replace_extension(".json");
    writeFileAtomic(m, e.dump(2) + "\n");
    if (progress) progress("exported " + export_weights.string() + " and " + m.string());
  }
  return r;
}

}  // namespace foresight
