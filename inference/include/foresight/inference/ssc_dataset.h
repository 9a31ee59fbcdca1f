#pragma once
/// The scene-completion training set (DESIGN.md §9): per generated house one shard file of
/// samples (pose, volume, the grid encoder's input code, ground-truth labels and the thesis's
/// evaluation mask, and optionally the depth image that PALNet's encoder needs, zlib-compressed),
/// and a manifest that names every shard with its split, sample count and CRC-32. Any sample can
/// be re-rendered from the manifest's seeds.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/image.h"
#include "foresight/inference/ssc_encoder.h"
#include "foresight/inference/ssc_grid_encoder.h"
#include "foresight/inference/ssc_volume.h"

namespace foresight {

/// Bumped whenever the shard layout or the manifest's meaning changes.
/// Version 2 added the optional depth image per sample.
inline constexpr int kSscDatasetFormatVersion = 2;

/// Depth in dataset samples is quantised to this step (1/8 mm, stored as uint16: 0–8.19 m);
/// deeper pixels are invalid (0). The dataset encodes every input from the quantised depth, so a
/// stored depth image re-encodes to exactly the stored grid code.
inline constexpr double kSscDepthQuantumM = 1.0 / 8000.0;
/// `depth` rounded to kSscDepthQuantumM, pixels beyond the uint16 range set invalid (0).
DepthImage quantizeSscDepth(const DepthImage& depth);

struct SscSample {
  uint64_t scene_seed = 0;
  int frame = 0;
  Transform T_W_C = Transform::Identity();
  SscVolume volume = SscVolume::nyuConvention(Vec3d::Zero());
  /// encodeSscGrid of the frame (kSscCoarseCount bytes, tensor order).
  std::vector<uint8_t> grid;
  /// coarseLabelsFromGroundTruth: class 0–11, or kUnknownLabel (255, ignored).
  std::vector<uint8_t> labels;
  /// SscCoarseMasks::nonempty of the frame's flipped TSDF: the voxels eval-ssc scores.
  std::vector<uint8_t> eval_mask;
  /// The frame's depth (quantised, see kSscDepthQuantumM) when the dataset stores depth
  /// (`foresight dataset --with-depth`), else empty. PALNet's inputs are encoded from it.
  DepthImage depth;
};

struct SscDatasetScene {
  uint64_t seed = 0;
  std::string preset;  ///< house generator preset
  std::string split;   ///< "train", "val" or "test"
  std::string file;    ///< shard, relative to the dataset folder
  int samples = 0;
  uint32_t crc32 = 0;  ///< of the whole shard file
  double size_scale = 1.0;  ///< the generator's footprint scale (manifests before it was recorded: 1)
};

struct SscDatasetManifest {
  int format_version = kSscDatasetFormatVersion;
  int grid_encoding_version = kSscGridEncodingVersion;
  uint64_t seed = 0;         ///< first scene seed and pose seed of `foresight dataset`
  int frames_per_scene = 0;
  double voxel_size_m = 0.08;
  SscGridEncoderConfig grid_encoder;
  /// The full configuration the data was generated with (camera, noise, generator, placement).
  std::string config_yaml;
  /// Whether every sample holds its depth image; then `intrinsics` is the camera that took it
  /// and `encoder` the fine-TSDF encoder configuration of the pipeline that generated it (what
  /// PALNet training and evaluation encode with).
  bool with_depth = false;
  CameraIntrinsics intrinsics;
  SscEncoderConfig encoder;
  /// The viewpoint sampler's settings, by name (manifests before they were recorded: empty).
  std::vector<std::pair<std::string, double>> viewpoints;
  std::vector<SscDatasetScene> scenes;

  int samples(const std::string& split) const;
};

// The format as bytes (core libraries do no file I/O: tools/io writes and reads the files).

/// One shard's bytes.
std::string encodeSscShard(const std::vector<SscSample>& samples);
/// The CRC-32 a manifest records for a shard's bytes.
uint32_t sscShardCrc(const std::string& bytes);
/// Parses a shard; throws std::invalid_argument naming `name` (truncated, bad magic or version,
/// corrupt compressed block, wrong sizes).
std::vector<SscSample> decodeSscShard(const std::string& bytes, const std::string& name);
/// Parses a shard listed in `manifest` as `entry` after checking its CRC-32, its sample count and
/// each sample's depth image against the manifest.
std::vector<SscSample> checkedShardSamples(const SscDatasetManifest& manifest,
                                           const SscDatasetScene& entry, const std::string& bytes,
                                           const std::string& name);

/// manifest.json's text.
std::string sscManifestJson(const SscDatasetManifest& manifest);
/// Parses and checks manifest.json's text: a format or grid-encoding version other than this
/// build's, a missing field or an unknown split throws std::invalid_argument naming `name` and
/// the field.
SscDatasetManifest parseSscManifest(const std::string& text, const std::string& name);

struct SscDataset {
  SscDatasetManifest manifest;
  std::vector<SscSample> samples;
};
}  // namespace foresight
