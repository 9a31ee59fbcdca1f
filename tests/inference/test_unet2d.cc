// UNet2d and the trainer (UNet2d, PALNet fine-tuning): tensor layouts, exact weight files and
// checkpoints, a loss that falls, and the dataset's labels and stored depth against what the
// camera sees. Torch label (seconds per test).
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/common/atomic_file.h"
#include "foresight/common/semantic_class.h"
#include "foresight/inference/scene_completion_model.h"
#include "foresight/inference/ssc_evaluation.h"
#include "foresight/inference/ssc_training.h"
#include "foresight/studies/ssc_dataset_gen.h"
#include "foresight/io/ssc_dataset_io.h"
#include "foresight/io/training_run_folder.h"
#include "palnet_module.h"
#include "test_paths.h"
#include "unet2d_module.h"

namespace foresight {
namespace {

// Small houses, four frames each with their depth images, depth noise off so that surfaces are
// exact.
SscDatasetSpec tinySpec(int scenes) {
  SscDatasetSpec spec;
  spec.with_depth = true;
  spec.config.camera.noise.enabled = false;
  spec.config.scene.generator.size_scale = 0.8;
  spec.scenes = scenes;
  spec.frames_per_scene = 4;
  spec.seed = 7;
  return spec;
}

// Generated once per test program: three houses (train, val, test).
const std::filesystem::path& tinyDataset() {
  static test::TempDir* dir = nullptr;
  if (!dir) {
    dir = new test::TempDir();
    generateSscDataset(tinySpec(3), dir->path(), nullptr);
  }
  return dir->path();
}

SscTrainConfig tinyConfig() {
  SscTrainConfig c;
  c.width = 8;
  c.epochs = 2;
  c.batch_size = 2;
  c.lr_step_epochs = 1;
  c.lr_gamma = 0.5;
  c.learning_rate = 3e-3;
  c.log_every_steps = 0;
  return c;
}

void expectSameTensors(const std::filesystem::path& a, const std::filesystem::path& b) {
  unet2d::Unet2d x = unet2d::loadWeights(a), y = unet2d::loadWeights(b);
  const auto px = x->named_parameters(), py = y->named_parameters();
  ASSERT_EQ(px.size(), py.size());
  for (const auto& p : px) EXPECT_TRUE(torch::equal(p.value(), py[p.key()])) << p.key();
  const auto bx = x->named_buffers(), by = y->named_buffers();
  for (const auto& buffer : bx) {
    if (buffer.value().scalar_type() == torch::kFloat32) {
      EXPECT_TRUE(torch::equal(buffer.value(), by[buffer.key()])) << buffer.key();
    }
  }
}

TEST(Unet2d, HeightBecomesChannelsAndLogitsReturnToTensorOrder) {
  torch::Tensor codes = torch::zeros({1, 60, 36, 60}, torch::kUInt8);
  codes[0][11][7][42] = int64_t(kGridSurface);
  codes[0][3][20][5] = int64_t(gridCodeOfDistance(0.5));
  const torch::Tensor f = unet2d::gridFeatures(codes);
  ASSERT_EQ(f.sizes(), (std::vector<int64_t>{1, 108, 60, 60}));
  // Channel = feature · 36 + height; pixel = (a, c).
  EXPECT_EQ(f[0][0 * 36 + 7][11][42].item<float>(), 1.0f);   // surface
  EXPECT_EQ(f[0][1 * 36 + 7][11][42].item<float>(), 1.0f);   // seen
  EXPECT_EQ(f[0][2 * 36 + 7][11][42].item<float>(), 0.0f);   // no distance on a surface
  EXPECT_EQ(f[0][0 * 36 + 20][3][5].item<float>(), 0.0f);
  EXPECT_EQ(f[0][1 * 36 + 20][3][5].item<float>(), 1.0f);
  EXPECT_NEAR(f[0][2 * 36 + 20][3][5].item<float>(), 0.5f, 1.0f / 253);
  EXPECT_NEAR(f.sum().item<double>(), 3.0 + f[0][2 * 36 + 20][3][5].item<double>(), 1e-6);
  // Output channel = class · 36 + height.
  torch::Tensor y = torch::zeros({1, 432, 60, 60});
  y[0][9 * 36 + 30][4][50] = 1.0f;
  const torch::Tensor v = unet2d::logitsToVolume(y);
  ASSERT_EQ(v.sizes(), (std::vector<int64_t>{1, 12, 60, 36, 60}));
  EXPECT_EQ(v[0][9][4][30][50].item<float>(), 1.0f);
  EXPECT_EQ(v.sum().item<float>(), 1.0f);
}

TEST(Unet2d, WeightFilesRoundTripExactlyAndBadFilesAreClearErrors) {
  test::TempDir dir;
  torch::manual_seed(3);
  unet2d::Unet2d net(8);
  // Non-trivial batch-norm statistics: one training-mode pass.
  net->train();
  net->forward(torch::randn({2, 108, 60, 60}));
  net->eval();
  const auto file = dir.path() / "w.pt";
  writeFileAtomic(file, unet2d::weightBytes(net));
  unet2d::Unet2d back = unet2d::loadWeights(file);
  back->eval();
  const torch::Tensor x = torch::randn({1, 108, 60, 60});
  EXPECT_TRUE(torch::equal(net->forward(x), back->forward(x)));
  EXPECT_EQ(back->width(), 8);

  SceneCompletionModelConfig mc;
  mc.model = "unet2d";
  mc.weights = file.string();
  const auto model = loadSceneCompletionModel(mc);
  EXPECT_EQ(model->name(), "unet2d");
  EXPECT_EQ(model->inputKind(), SscInputKind::kCoarseGrid);

  auto expectError = [&](const std::filesystem::path& f, const std::string& part) {
    mc.weights = f.string();
    try {
      loadSceneCompletionModel(mc);
      ADD_FAILURE() << "no error for " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError(dir.path() / "missing.pt", "cannot open");
  auto rewrite = [&](const std::string& name,
                     const std::function<void(c10::Dict<std::string, at::Tensor>&)>& edit) {
    c10::Dict<std::string, at::Tensor> dict;
    for (const auto& p : net->named_parameters()) dict.insert(p.key(), p.value().detach());
    for (const auto& b : net->named_buffers()) {
      if (b.value().scalar_type() == torch::kFloat32) dict.insert(b.key(), b.value());
    }
    dict.insert("foresight.meta", torch::tensor({int64_t(1), int64_t(kSscGridEncodingVersion), int64_t(8)}));
    edit(dict);
    const auto bytes = torch::pickle_save(c10::IValue(dict));
    writeFileAtomic(dir.path() / name, std::string(bytes.begin(), bytes.end()));
    return dir.path() / name;
  };
  expectError(rewrite("nometa.pt", [](auto& d) { EXPECT_EQ(d.erase("foresight.meta"), 1u); }), "foresight.meta");
  expectError(rewrite("enc.pt", [](auto& d) { d.insert_or_assign("foresight.meta", torch::tensor({int64_t(1), int64_t(99), int64_t(8)})); }),
              "grid encoding version 99");
  expectError(rewrite("missing_tensor.pt", [](auto& d) { EXPECT_EQ(d.erase("head.weight"), 1u); }),
              "missing tensor 'head.weight'");
  expectError(rewrite("extra.pt", [](auto& d) { d.insert("enc9.weight", torch::zeros({3})); }),
              "unexpected tensor 'enc9.weight'");
  expectError(rewrite("shape.pt", [](auto& d) { d.insert_or_assign("head.bias", torch::zeros({5})); }),
              "'head.bias' has shape");
  // A PALNet file is not a UNet2d file.
  expectError(rewrite("palnet_like.pt", [](auto& d) {
                d.clear();
                d.insert("fc12.weight", torch::zeros({12, 128, 1, 1, 1}));
              }),
              "foresight.meta");
}

TEST(Unet2dTraining, AFewIterationsLowerTheLossAndScoresAreReported) {
  const SscDataset train = loadSscDataset(tinyDataset(), "train");
  const SscDataset val = loadSscDataset(tinyDataset(), "val");
  ASSERT_EQ(train.samples.size(), 4u);
  ASSERT_EQ(val.samples.size(), 4u);
  test::TempDir out;
  SscTrainConfig c = tinyConfig();
  c.epochs = 8;
  c.batch_size = 1;
  c.lr_step_epochs = 100;
  c.mirror_augmentation = false;
  const SscTrainResult r = trainSceneCompletion(c, train, val, out.path(), false, nullptr);
  ASSERT_EQ(r.epochs.size(), 8u);
  for (size_t e = 1; e < r.epochs.size(); ++e) {
    EXPECT_LT(r.epochs[e].train_loss, r.epochs[e - 1].train_loss) << "epoch " << e + 1;
  }
  EXPECT_LT(r.epochs.back().train_loss, 0.85 * r.epochs.front().train_loss);
  for (const auto& e : r.epochs) EXPECT_TRUE(std::isfinite(e.validation.sc_iou));
  EXPECT_GE(r.best_epoch, 1);
  EXPECT_EQ(r.best_validation.miou, r.epochs[size_t(r.best_epoch - 1)].validation.miou);
  for (const auto& e : r.epochs) EXPECT_LE(e.validation.miou, r.best_validation.miou);
  // The weights it keeps score as the trainer said, through the model interface.
  SceneCompletionModelConfig mc;
  mc.model = "unet2d";
  mc.weights = (out.path() / "best.pt").string();
  const auto model = loadSceneCompletionModel(mc);
  const SscScores s = scoreSsc(evaluateOnSamples(*model, val));
  EXPECT_NEAR(s.sc_iou, r.best_validation.sc_iou, 1e-12);
  EXPECT_NEAR(s.miou, r.best_validation.miou, 1e-12);
  EXPECT_TRUE(std::filesystem::exists(out.path() / "log.csv"));
}

TEST(Unet2dTraining, AnInterruptedRunResumesToTheUninterruptedResult) {
  const SscDataset train = loadSscDataset(tinyDataset(), "train");
  const SscDataset val = loadSscDataset(tinyDataset(), "val");
  SscTrainConfig c = tinyConfig();
  c.epochs = 3;
  test::TempDir whole, parts;
  const SscTrainResult a = trainSceneCompletion(c, train, val, whole.path(), false, nullptr);
  // Interrupted after the first epoch's checkpoint (the progress line of its end throws).
  try {
    trainSceneCompletion(c, train, val, parts.path(), false, [](const std::string& line) {
      if (line.rfind("epoch 1/", 0) == 0 && line.find("validation") != std::string::npos) {
        throw std::runtime_error("interrupted");
      }
    });
    ADD_FAILURE() << "not interrupted";
  } catch (const std::runtime_error&) {
  }
  ASSERT_TRUE(std::filesystem::exists(parts.path() / "checkpoint.pt"));
  // Another optimisation setting must not continue it.
  SscTrainConfig other = c;
  other.learning_rate *= 2;
  try {
    trainSceneCompletion(other, train, val, parts.path(), true, nullptr);
    ADD_FAILURE() << "resumed under another config";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.pt"), std::string::npos) << e.what();
  }
  const SscTrainResult b = trainSceneCompletion(c, train, val, parts.path(), true, nullptr);
  ASSERT_EQ(b.epochs.size(), a.epochs.size());
  for (size_t e = 0; e < a.epochs.size(); ++e) {
    EXPECT_EQ(b.epochs[e].train_loss, a.epochs[e].train_loss) << e;
    EXPECT_EQ(b.epochs[e].learning_rate, a.epochs[e].learning_rate) << e;
    EXPECT_EQ(b.epochs[e].validation.sc_iou, a.epochs[e].validation.sc_iou) << e;
    EXPECT_EQ(b.epochs[e].validation.miou, a.epochs[e].validation.miou) << e;
  }
  EXPECT_EQ(b.best_epoch, a.best_epoch);
  expectSameTensors(whole.path() / "last.pt", parts.path() / "last.pt");
  expectSameTensors(whole.path() / "best.pt", parts.path() / "best.pt");
  // Resuming a finished run trains nothing more and keeps its result.
  const SscTrainResult again = trainSceneCompletion(c, train, val, parts.path(), true, nullptr);
  EXPECT_EQ(again.epochs.size(), a.epochs.size());
  expectSameTensors(whole.path() / "last.pt", parts.path() / "last.pt");
}

TEST(SscDatasetGeneration, LabelsAgreeWithWhatTheCameraSees) {
  // Noise off: a voxel holding a measured surface point is occupied in the ground truth, or it
  // touches an occupied voxel (a point on a face that is also a voxel face, such as the floor
  // z = 0, falls into the free voxel above); a voxel well in front of the measured surface
  // (≥ 0.2 m) is free.
  const std::filesystem::path dir = tinyDataset();
  int64_t surface = 0, surface_occupied = 0, surface_touching = 0, free_ = 0, free_empty = 0,
          masked = 0;
  const int dims[3] = {kSscCoarseDims[0], kSscCoarseDims[1], kSscCoarseDims[2]};
  for (const char* split : {"train", "val", "test"}) {
    for (const SscSample& s : loadSscDataset(dir, split).samples) {
      for (int64_t v = 0; v < kSscCoarseCount; ++v) {
        const uint8_t label = s.labels[size_t(v)];
        if (label == kUnknownLabel) continue;
        masked += s.eval_mask[size_t(v)] != 0;
        const uint8_t code = s.grid[size_t(v)];
        if (code == kGridSurface) {
          ++surface;
          bool touching = label != 0;
          const Vec3i c = SscVolume::coarseFromIndex(v);
          for (int axis = 0; axis < 3 && !touching; ++axis) {
            for (int d : {-1, 1}) {
              Vec3i n = c;
              n[axis] += d;
              if (n[axis] < 0 || n[axis] >= dims[axis]) continue;
              const uint8_t ln = s.labels[size_t(SscVolume::coarseIndex(n.x(), n.y(), n.z()))];
              touching |= ln != 0 && ln != kUnknownLabel;
            }
          }
          surface_occupied += label != 0;
          surface_touching += touching;
        } else if (code >= 2 && gridDistanceOfCode(code) >= 0.5) {
          ++free_;
          free_empty += label == 0;
        }
      }
    }
  }
  ASSERT_GT(surface, 10000);
  ASSERT_GT(free_, 100000);
  EXPECT_GT(masked, 10000);
  EXPECT_GT(double(surface_touching) / double(surface), 0.995)
      << surface_touching << " of " << surface << " (" << surface_occupied << " occupied)";
  EXPECT_GT(double(free_empty) / double(free_), 0.995) << free_empty << " of " << free_;
  // Splits by scene seed, and the same spec gives the same files.
  const SscDatasetManifest m = readSscManifest(dir);
  ASSERT_EQ(m.scenes.size(), 3u);
  EXPECT_EQ(m.scenes[0].split, "train");
  EXPECT_EQ(m.scenes[1].split, "val");
  EXPECT_EQ(m.scenes[2].split, "test");
  test::TempDir again;
  const SscDatasetManifest one = generateSscDataset(tinySpec(1), again.path(), nullptr);
  EXPECT_EQ(one.scenes[0].crc32, m.scenes[0].crc32);
}

TEST(SscDatasetGeneration, StoredDepthReencodesToTheStoredInputs) {
  // The dataset encodes from the depth it stores, so PALNet's fine TSDF encoded from a stored
  // depth image is the frame the grid code and the evaluation mask came from.
  const SscDataset d = loadSscDataset(tinyDataset(), "train");
  ASSERT_TRUE(d.manifest.with_depth);
  ASSERT_EQ(d.samples.size(), 4u);
  for (const SscSample& s : d.samples) {
    ASSERT_EQ(s.depth.width, d.manifest.intrinsics.width);
    ASSERT_EQ(s.depth.height, d.manifest.intrinsics.height);
    EXPECT_EQ(quantizeSscDepth(s.depth).data, s.depth.data);
    int valid = 0;
    for (float z : s.depth.data) valid += z > 0;
    EXPECT_GT(valid, s.depth.width * s.depth.height / 2);
    EXPECT_EQ(encodeSscGrid(s.depth, d.manifest.intrinsics, s.T_W_C, s.volume,
                            d.manifest.grid_encoder),
              s.grid);
    const SscInput in = sampleInput(s, d.manifest, SscInputKind::kFineTsdf);
    EXPECT_EQ(coarseEvaluationMasks(in.tsdf).nonempty, s.eval_mask);
    EXPECT_GT(in.surface_voxels, 1000);
  }
  // A dataset without depth cannot feed PALNet: the error says how to make one.
  SscDataset no_depth = d;
  no_depth.manifest.with_depth = false;
  for (SscSample& s : no_depth.samples) s.depth = DepthImage();
  try {
    sampleInput(no_depth.samples[0], no_depth.manifest, SscInputKind::kFineTsdf);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--with-depth"), std::string::npos) << e.what();
  }
}

TEST(PalnetFineTuning, TheSameTrainerLowersPalnetsLossAndItsWeightsScoreAsReported) {
  // PALNet takes seconds per sample on 2 cores: two training frames, one validation frame.
  SscDataset train = loadSscDataset(tinyDataset(), "train");
  SscDataset val = loadSscDataset(tinyDataset(), "val");
  train.samples.resize(2);
  val.samples.resize(1);
  SscTrainConfig c = tinyConfig();
  c.model = "palnet";
  c.mirror_augmentation = false;
  c.epochs = 2;
  c.batch_size = 2;  // two passes of one sample per step: gradients summed over the passes
  c.lr_step_epochs = 100;
  c.learning_rate = 1e-3;
  test::TempDir out;
  const SscTrainResult r = trainSceneCompletion(c, train, val, out.path(), false, nullptr);
  ASSERT_EQ(r.epochs.size(), 2u);
  EXPECT_LT(r.epochs[1].train_loss, r.epochs[0].train_loss);
  for (const auto& e : r.epochs) EXPECT_TRUE(std::isfinite(e.validation.sc_iou));
  // best.pt is a PALNet weight file (the layout of shared/models/) that `ssc.model: palnet`
  // loads, and it scores on the validation split exactly as the trainer reported.
  SceneCompletionModelConfig mc;
  mc.model = "palnet";
  mc.weights = (out.path() / "best.pt").string();
  const auto model = loadSceneCompletionModel(mc);
  const SscScores s = scoreSsc(evaluateOnSamples(*model, val));
  EXPECT_EQ(s.sc_iou, r.best_validation.sc_iou);
  EXPECT_EQ(s.miou, r.best_validation.miou);

  // Fine-tuning from a weight file starts where that file is: one epoch at a learning rate too
  // small to move the weights far reproduces last.pt's validation scores (a seeded start would
  // score far from them).
  SscTrainConfig tune = c;
  tune.init_weights = (out.path() / "last.pt").string();
  tune.epochs = 1;
  tune.learning_rate = 1e-8;
  tune.optimizer = "sgd";
  tune.momentum = 0;
  tune.weight_decay = 0;
  test::TempDir out2;
  const SscTrainResult t = trainSceneCompletion(tune, train, val, out2.path(), false, nullptr);
  EXPECT_NEAR(t.epochs[0].validation.sc_iou, r.epochs.back().validation.sc_iou, 1e-3);

  // PALNet reads depth: a dataset without it, or mirroring, is refused with the reason.
  SscDataset no_depth = train;
  no_depth.manifest.with_depth = false;
  try {
    trainSceneCompletion(c, no_depth, val, out2.path(), false, nullptr);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--with-depth"), std::string::npos) << e.what();
  }
  SscTrainConfig mirrored = c;
  mirrored.mirror_augmentation = true;
  try {
    mirrored.validate("train");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("train.mirror_augmentation"), std::string::npos)
        << e.what();
  }
}

int runCli(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = std::string(FORESIGHT_CLI_PATH) + " " + args + " > " + log.string() +
                          " 2>&1";
  return std::system(cmd.c_str());
}

TEST(LearnCommands, DatasetTrainExportAndEvalSscSideBySide) {
  test::TempDir tmp;
  const auto data = tmp.path() / "data", run = tmp.path() / "run";
  const auto exported = tmp.path() / "models" / "tiny.pt";
  ASSERT_EQ(runCli("dataset --preset apartment --size-scale 0.8 --scenes 3 --frames-per-scene 2 "
                   "--seed 11 --out " + data.string(), tmp.path() / "dataset.log"), 0);
  const SscDatasetManifest m = readSscManifest(data);
  EXPECT_EQ(m.samples("train") + m.samples("val") + m.samples("test"), 6);
  // A training config with a bad field is refused, naming the file and the field.
  writeFileAtomic(tmp.path() / "bad.yaml", "train:\n  optimizer: rmsprop\n");
  EXPECT_NE(runCli("train --config " + (tmp.path() / "bad.yaml").string() + " --data " +
                       data.string() + " --out " + run.string(), tmp.path() / "bad.log"), 0);
  const std::string bad = readFile(tmp.path() / "bad.log");
  EXPECT_NE(bad.find("bad.yaml"), std::string::npos) << bad;
  EXPECT_NE(bad.find("train.optimizer"), std::string::npos) << bad;
  EXPECT_FALSE(std::filesystem::exists(run / "checkpoint.pt"));

  writeFileAtomic(tmp.path() / "t.yaml", "train:\n  width: 8\n  epochs: 2\n  batch_size: 2\n");
  ASSERT_EQ(runCli("train --config " + (tmp.path() / "t.yaml").string() + " --data " +
                       data.string() + " --out " + run.string() + " --export " +
                       exported.string(), tmp.path() / "train.log"), 0)
      << readFile(tmp.path() / "train.log");
  for (const char* f : {"best.pt", "last.pt", "checkpoint.pt", "log.csv", "manifest.json", "train.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(run / f)) << f;
  }
  EXPECT_TRUE(std::filesystem::exists(exported));
  const std::string manifest = readFile(tmp.path() / "models" / "tiny.json");
  for (const char* key : {"\"git_revision\"", "\"train_scene_seeds\"", "\"validation\"", "\"test\"",
                          "\"train_config\"", "\"epochs\": 2"}) {
    EXPECT_NE(manifest.find(key), std::string::npos) << key;
  }
  // eval-ssc on a held-out house: the exported network beside itself under a second label.
  ASSERT_EQ(runCli("eval-ssc --preset apartment --scene-seed 50 --scenes 1 --frames-per-scene 1 "
                   "--model unet2d --weights " + exported.string() + " --model unet2d --weights " +
                   exported.string() + " --out " + (tmp.path() / "eval").string(),
                   tmp.path() / "eval.log"), 0)
      << readFile(tmp.path() / "eval.log");
  const std::string summary = readFile(tmp.path() / "eval" / "summary.csv");
  EXPECT_NE(summary.find("\nunet2d,0,evaluated,1,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\nunet2d#2,0,evaluated,1,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\nunet2d,0,out_of_view,1,"), std::string::npos) << summary;
}

}  // namespace
}  // namespace foresight
