#pragma once
/// SSC dataset folders on disk: one shard per scene and manifest.json (the format itself is
/// inference/ssc_dataset.h's). Every write is atomic; every read error names the file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "foresight/inference/ssc_dataset.h"

namespace foresight {

/// Writes one shard atomically and returns its CRC-32.
uint32_t writeSscShard(const std::filesystem::path& file, const std::vector<SscSample>& samples);
/// Reads a shard; throws std::invalid_argument naming the file (missing, truncated, bad magic
/// or version, corrupt compressed block, wrong sizes).
std::vector<SscSample> readSscShard(const std::filesystem::path& file);

/// `dir`/manifest.json, written atomically.
void writeSscManifest(const std::filesystem::path& dir, const SscDatasetManifest& manifest);
/// Reads and checks `dir`/manifest.json (parseSscManifest).
SscDatasetManifest readSscManifest(const std::filesystem::path& dir);

/// The samples of one split (all shards of that split, in manifest order). Each shard's CRC-32
/// and sample count are checked against the manifest.
SscDataset loadSscDataset(const std::filesystem::path& dir, const std::string& split);

}  // namespace foresight
