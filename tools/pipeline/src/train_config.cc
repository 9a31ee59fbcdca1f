#include "foresight/pipeline/train_config.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "foresight/common/atomic_file.h"
#include "foresight/common/semantic_class.h"
#include "foresight/pipeline/episode.h"
#include "yaml_reader.h"

namespace foresight {

using internal::YamlReader;

SscTrainConfig parseTrainConfig(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = internal::parseYaml(yaml_text, source);
  SscTrainConfig c;
  YamlReader top(root, source, "");
  YamlReader r = top.child("train");
  r.read("model", &c.model);
  r.read("width", &c.width);
  r.read("optimizer", &c.optimizer);
  r.read("learning_rate", &c.learning_rate);
  r.read("momentum", &c.momentum);
  r.read("weight_decay", &c.weight_decay);
  r.read("epochs", &c.epochs);
  r.read("batch_size", &c.batch_size);
  r.read("lr_step_epochs", &c.lr_step_epochs);
  r.read("lr_gamma", &c.lr_gamma);
  r.read("empty_weight", &c.empty_weight);
  r.read("frequency_weighting", &c.frequency_weighting);
  r.read("mirror_augmentation", &c.mirror_augmentation);
  r.read("seed", &c.seed);
  r.read("num_threads", &c.num_threads);
  r.read("init_weights", &c.init_weights);
  r.read("log_every_steps", &c.log_every_steps);
  r.finish();
  top.finish();
  try {
    c.validate("train");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return c;
}

SscTrainConfig loadTrainConfig(const std::filesystem::path& path) {
  SscTrainConfig c = parseTrainConfig(internal::readConfigText(path), path.string());
  c.init_weights = internal::resolveAgainst(path.parent_path(), c.init_weights);
  return c;
}

std::string trainConfigToYaml(const SscTrainConfig& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "train" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << c.model;
  out << YAML::Key << "width" << YAML::Value << c.width;
  out << YAML::Key << "optimizer" << YAML::Value << c.optimizer;
  out << YAML::Key << "learning_rate" << YAML::Value << c.learning_rate;
  out << YAML::Key << "momentum" << YAML::Value << c.momentum;
  out << YAML::Key << "weight_decay" << YAML::Value << c.weight_decay;
  out << YAML::Key << "epochs" << YAML::Value << c.epochs;
  out << YAML::Key << "batch_size" << YAML::Value << c.batch_size;
  out << YAML::Key << "lr_step_epochs" << YAML::Value << c.lr_step_epochs;
  out << YAML::Key << "lr_gamma" << YAML::Value << c.lr_gamma;
  out << YAML::Key << "empty_weight" << YAML::Value << c.empty_weight;
  out << YAML::Key << "frequency_weighting" << YAML::Value << c.frequency_weighting;
  out << YAML::Key << "mirror_augmentation" << YAML::Value << c.mirror_augmentation;
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  out << YAML::Key << "num_threads" << YAML::Value << c.num_threads;
  out << YAML::Key << "init_weights" << YAML::Value << c.init_weights;
  out << YAML::Key << "log_every_steps" << YAML::Value << c.log_every_steps;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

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
  mc.weights = r.training.best_weights.string();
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
    writeFileAtomic(export_weights, readFile(r.training.best_weights));
    std::filesystem::path m = export_weights;
    m.replace_extension(".json");
    writeFileAtomic(m, e.dump(2) + "\n");
    if (progress) progress("exported " + export_weights.string() + " and " + m.string());
  }
  return r;
}

}  // namespace foresight
