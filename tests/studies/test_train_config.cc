// Training configs: the shipped files load and round-trip; errors name the file and the key.
#include <gtest/gtest.h>

#include <filesystem>

#include "foresight/studies/train_config.h"
#include "test_paths.h"

namespace foresight {
namespace {

TEST(TrainConfig, TheShippedTrainingConfigsLoadAndRoundTrip) {
  const auto files = test::yamlFilesIn(test::sourceDir() / "config" / "train");
  for (const auto& file : files) {
    const SscTrainConfig c = loadTrainConfig(file);
    const SscTrainConfig again = parseTrainConfig(trainConfigToYaml(c), "again");
    EXPECT_EQ(trainConfigToYaml(again), trainConfigToYaml(c)) << file;
  }
  EXPECT_GE(files.size(), 2u);
  const SscTrainConfig palnet =
      loadTrainConfig(test::sourceDir() / "config" / "train" / "palnet_finetune.yaml");
  EXPECT_EQ(palnet.model, "palnet");
  // Its start is the thesis's weights, next to the repository, resolved against the file.
  EXPECT_EQ(std::filesystem::path(palnet.init_weights).filename(), "palnet_nyu.pt");
  EXPECT_TRUE(std::filesystem::path(palnet.init_weights).is_absolute());
}

TEST(TrainConfig, AnUnknownNetworkOrMirroredPalnetIsRefusedNamingFileAndField) {
  auto error = [](const std::string& yaml) {
    try {
      parseTrainConfig(yaml, "t.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = error("train:\n  model: resnet\n");
  EXPECT_NE(unknown.find("t.yaml"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("train.model"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unet2d, palnet"), std::string::npos) << unknown;
  const std::string mirrored = error("train:\n  model: palnet\n  mirror_augmentation: true\n");
  EXPECT_NE(mirrored.find("train.mirror_augmentation"), std::string::npos) << mirrored;
  EXPECT_EQ(error("train:\n  model: palnet\n  mirror_augmentation: false\n"), "no error");
}

}  // namespace
}  // namespace foresight
