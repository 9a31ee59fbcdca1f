#pragma once
/// `foresight dataset` (DESIGN.md §9): depth frames from seeded valid MAV viewpoints in
/// generated houses, encoded for UNet2d (and optionally kept for PALNet), labelled from the ground-truth voxelisation, split into
/// train / validation / test by scene seed.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "foresight/inference/ssc_dataset.h"
#include "foresight/studies/camera_paths.h"
#include "foresight/pipeline/config.h"
#include "foresight/scenes/house_generator.h"

namespace foresight {

struct SscDatasetSpec {
  /// Camera (and its depth noise), ground-truth grid, generator, SSC placement and encoders;
  /// config.seed seeds the depth noise.
  ForesightConfig config;
  int scenes = 40;
  int frames_per_scene = 50;
  /// Scene i has seed `seed + i`; poses are drawn from hash(seed, scene seed).
  uint64_t seed = 100;
  /// Generator presets, cycled over the scenes.
  std::vector<HousePreset> presets = {HousePreset::kApartment, HousePreset::kHouse,
                                      HousePreset::kOffice};
  /// Footprint scale of each preset entry (same length as `presets`), or empty: every scene at
  /// the config's scene.generator.size_scale.
  std::vector<double> size_scales;
  /// Shares of the scenes held out (the last ones, by seed); each held-out split gets at least
  /// one scene when there are three or more.
  double val_fraction = 0.1;
  double test_fraction = 0.1;
  ViewpointSamplerConfig viewpoints;
  /// Also store every frame's depth image (~0.3 MB a frame compressed), which PALNet training
  /// and evaluation need to encode its fine TSDF.
  bool with_depth = false;

  void validate() const;
};

/// The split of scene `index` of `count` under the spec's fractions.
std::string sscSplitOf(int index, int count, double val_fraction, double test_fraction);

/// Generates the dataset into `out_dir` (one shard per scene, then manifest.json) and returns
/// its manifest. Frames are rendered and encoded with the camera's and encoders' threads; the
/// output depends only on the spec. `progress` receives one line per scene.
SscDatasetManifest generateSscDataset(const SscDatasetSpec& spec,
                                      const std::filesystem::path& out_dir,
                                      const std::function<void(const std::string&)>& progress);

}  // namespace foresight
