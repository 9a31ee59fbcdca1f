#include "foresight/io/ssc_dataset_io.h"

#include <stdexcept>

#include "foresight/common/atomic_file.h"

namespace foresight {
namespace {

std::string readBytes(const std::filesystem::path& file) {
  try {
    return readFile(file);
  } catch (const std::runtime_error&) {
    throw std::invalid_argument(file.string() + ": cannot open");
  }
}

}  // namespace

uint32_t writeSscShard(const std::filesystem::path& file, const std::vector<SscSample>& samples) {
  const std::string bytes = encodeSscShard(samples);
  writeFileAtomic(file, bytes);
  return sscShardCrc(bytes);
}

std::vector<SscSample> readSscShard(const std::filesystem::path& file) {
  return decodeSscShard(readBytes(file), file.string());
}

void writeSscManifest(const std::filesystem::path& dir, const SscDatasetManifest& manifest) {
  writeFileAtomic(dir / "manifest.json", sscManifestJson(manifest));
}

SscDatasetManifest readSscManifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "manifest.json";
  return parseSscManifest(readBytes(file), file.string());
}

SscDataset loadSscDataset(const std::filesystem::path& dir, const std::string& split) {
  SscDataset d{readSscManifest(dir), {}};
  for (const SscDatasetScene& s : d.manifest.scenes) {
    if (s.split != split) continue;
    const std::filesystem::path shard = dir / s.file;
    // Read once: checked, then parsed.
    for (SscSample& x : checkedShardSamples(d.manifest, s, readBytes(shard), shard.string())) {
      d.samples.push_back(std::move(x));
    }
  }
  return d;
}

}  // namespace foresight
