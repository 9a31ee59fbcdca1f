#include "foresight/inference/ssc_dataset.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "foresight/common/check.h"

namespace foresight {
namespace {

constexpr char kMagic[4] = {'F', 'S', 'S', 'D'};
constexpr size_t kVoxels = size_t(kSscCoarseCount);

class Writer {
 public:
  template <typename T>
  void put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes.append(p, sizeof(T));
  }
  std::string bytes;
};

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& file) : bytes_(bytes), file_(file) {}
  template <typename T>
  T get() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  const char* take(size_t n) {
    need(n);
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  bool done() const { return pos_ == bytes_.size(); }

 private:
  void need(size_t n) const {
    if (pos_ + n > bytes_.size()) {
      throw std::invalid_argument(file_ + ": truncated shard (needs " + std::to_string(pos_ + n) +
                                  " bytes, has " + std::to_string(bytes_.size()) + ")");
    }
  }
  const std::string& bytes_;
  std::string file_;
  size_t pos_ = 0;
};

uint32_t crcOf(const std::string& bytes) {
  return uint32_t(::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size())));
}

// Depth in steps of kSscDepthQuantumM; 0 for invalid pixels and those beyond the uint16 range.
uint16_t depthSteps(float d) {
  const double steps = std::isfinite(d) && d > 0 ? std::round(double(d) / kSscDepthQuantumM) : 0;
  return steps >= 1 && steps <= 65535 ? uint16_t(steps) : 0;
}

// zlib block: uint64 size, then the compressed bytes.
void putCompressed(Writer& w, const void* data, size_t bytes) {
  std::vector<uint8_t> packed(compressBound(uLong(bytes)));
  uLongf size = uLongf(packed.size());
  FORESIGHT_CHECK(compress2(packed.data(), &size, static_cast<const Bytef*>(data), uLong(bytes),
                            6) == Z_OK,
                  "zlib compression failed");
  w.put(uint64_t(size));
  w.bytes.append(reinterpret_cast<const char*>(packed.data()), size);
}

void takeCompressed(Reader& r, void* out, size_t bytes, const std::string& what) {
  const uint64_t size = r.get<uint64_t>();
  const char* packed = r.take(size);
  uLongf raw_size = uLongf(bytes);
  if (uncompress(static_cast<Bytef*>(out), &raw_size, reinterpret_cast<const Bytef*>(packed),
                 uLong(size)) != Z_OK ||
      raw_size != bytes) {
    throw std::invalid_argument(what);
  }
}

}  // namespace

DepthImage quantizeSscDepth(const DepthImage& depth) {
  DepthImage q = depth;
  for (float& d : q.data) d = float(double(depthSteps(d)) * kSscDepthQuantumM);
  return q;
}

int SscDatasetManifest::samples(const std::string& split) const {
  int n = 0;
  for (const SscDatasetScene& s : scenes) n += s.split == split ? s.samples : 0;
  return n;
}

std::string encodeSscShard(const std::vector<SscSample>& samples) {
  Writer w;
  w.bytes.append(kMagic, 4);
  w.put(uint32_t(kSscDatasetFormatVersion));
  w.put(uint32_t(samples.size()));
  std::vector<uint8_t> raw(3 * kVoxels);
  std::vector<uint16_t> depth;
  for (const SscSample& s : samples) {
    FORESIGHT_CHECK(s.grid.size() == kVoxels && s.labels.size() == kVoxels &&
                        s.eval_mask.size() == kVoxels,
                    "SSC sample volumes have the wrong size");
    w.put(s.scene_seed);
    w.put(int32_t(s.frame));
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) w.put(s.T_W_C.matrix()(r, c));
    }
    for (int n = 0; n < 3; ++n) w.put(s.volume.origin_W()[n]);
    for (int n = 0; n < 3; ++n) w.put(int8_t(s.volume.worldAxis(n)));
    for (int n = 0; n < 3; ++n) w.put(int8_t(s.volume.sign(n)));
    w.put(s.volume.fineVoxelM());
    std::memcpy(raw.data(), s.grid.data(), kVoxels);
    std::memcpy(raw.data() + kVoxels, s.labels.data(), kVoxels);
    std::memcpy(raw.data() + 2 * kVoxels, s.eval_mask.data(), kVoxels);
    putCompressed(w, raw.data(), raw.size());
    // Depth: int32 width and height (0 × 0 when not stored), then uint16 steps of
    // kSscDepthQuantumM (0 = invalid), compressed.
    w.put(int32_t(s.depth.width));
    w.put(int32_t(s.depth.height));
    if (s.depth.size() == 0) continue;
    FORESIGHT_CHECK(s.depth.size() == size_t(s.depth.width) * size_t(s.depth.height),
                    "SSC sample depth has the wrong size");
    depth.resize(s.depth.size());
    for (size_t k = 0; k < depth.size(); ++k) depth[k] = depthSteps(s.depth.data[k]);
    putCompressed(w, depth.data(), depth.size() * sizeof(uint16_t));
  }
  return w.bytes;
}

uint32_t sscShardCrc(const std::string& bytes) { return crcOf(bytes); }

namespace {

std::vector<SscSample> parseShard(const std::string& bytes, const std::string& file) {
  Reader r(bytes, file);
  if (std::memcmp(r.take(4), kMagic, 4) != 0) {
    throw std::invalid_argument(file + ": not a Foresight SSC shard (bad magic)");
  }
  const uint32_t version = r.get<uint32_t>();
  if (version != uint32_t(kSscDatasetFormatVersion)) {
    throw std::invalid_argument(file + ": shard format version " + std::to_string(version) +
                                ", this build reads version " +
                                std::to_string(kSscDatasetFormatVersion));
  }
  const uint32_t count = r.get<uint32_t>();
  std::vector<SscSample> out;
  out.reserve(count);
  std::vector<uint8_t> raw(3 * kVoxels);
  std::vector<uint16_t> depth;
  for (uint32_t i = 0; i < count; ++i) {
    SscSample s;
    s.scene_seed = r.get<uint64_t>();
    s.frame = r.get<int32_t>();
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 4; ++c) m(a, c) = r.get<double>();
    }
    s.T_W_C.matrix() = m;
    Vec3d origin;
    for (int n = 0; n < 3; ++n) origin[n] = r.get<double>();
    std::array<int, 3> axis{}, sign{};
    for (int n = 0; n < 3; ++n) axis[size_t(n)] = r.get<int8_t>();
    for (int n = 0; n < 3; ++n) sign[size_t(n)] = r.get<int8_t>();
    const double fine = r.get<double>();
    try {
      s.volume = SscVolume(origin, axis, sign, fine);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(file + ": sample " + std::to_string(i) + ": " + e.what());
    }
    const std::string where = file + ": sample " + std::to_string(i);
    takeCompressed(r, raw.data(), raw.size(), where + ": corrupt compressed volume block");
    s.grid.assign(raw.begin(), raw.begin() + long(kVoxels));
    s.labels.assign(raw.begin() + long(kVoxels), raw.begin() + long(2 * kVoxels));
    s.eval_mask.assign(raw.begin() + long(2 * kVoxels), raw.end());
    const int32_t width = r.get<int32_t>(), height = r.get<int32_t>();
    if (width < 0 || height < 0 || width > 16384 || height > 16384 ||
        (width == 0) != (height == 0)) {
      throw std::invalid_argument(where + ": depth size " + std::to_string(width) + "x" +
                                  std::to_string(height) + " is not an image size");
    }
    if (width > 0) {
      depth.resize(size_t(width) * size_t(height));
      takeCompressed(r, depth.data(), depth.size() * sizeof(uint16_t),
                     where + ": corrupt compressed depth block");
      s.depth = DepthImage(width, height);
      for (size_t k = 0; k < depth.size(); ++k) {
        s.depth.data[k] = float(double(depth[k]) * kSscDepthQuantumM);
      }
    }
    out.push_back(std::move(s));
  }
  if (!r.done()) throw std::invalid_argument(file + ": trailing bytes after the last sample");
  return out;
}

}  // namespace

std::vector<SscSample> decodeSscShard(const std::string& bytes, const std::string& name) {
  return parseShard(bytes, name);
}

std::string sscManifestJson(const SscDatasetManifest& m) {
  nlohmann::ordered_json j;
  j["format_version"] = m.format_version;
  j["grid_encoding_version"] = m.grid_encoding_version;
  j["seed"] = m.seed;
  j["frames_per_scene"] = m.frames_per_scene;
  j["voxel_size_m"] = m.voxel_size_m;
  j["grid_encoder"] = {{"truncation_m", m.grid_encoder.truncation_m},
                       {"min_depth_m", m.grid_encoder.min_depth_m},
                       {"max_depth_m", m.grid_encoder.max_depth_m}};
  j["with_depth"] = m.with_depth;
  if (m.with_depth) {
    j["intrinsics"] = {{"width", m.intrinsics.width}, {"height", m.intrinsics.height},
                       {"fx", m.intrinsics.fx},       {"fy", m.intrinsics.fy},
                       {"cx", m.intrinsics.cx},       {"cy", m.intrinsics.cy}};
    j["encoder"] = {{"margin_m", m.encoder.margin_m},
                    {"min_depth_m", m.encoder.min_depth_m},
                    {"max_depth_m", m.encoder.max_depth_m},
                    {"sample_offset", m.encoder.sample_offset}};
  }
  j["samples"] = {{"train", m.samples("train")}, {"val", m.samples("val")},
                  {"test", m.samples("test")}};
  nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
  for (const SscDatasetScene& s : m.scenes) {
    scenes.push_back({{"seed", s.seed}, {"preset", s.preset}, {"size_scale", s.size_scale},
                      {"split", s.split}, {"file", s.file}, {"samples", s.samples},
                      {"crc32", s.crc32}});
  }
  j["scenes"] = scenes;
  if (!m.viewpoints.empty()) {
    nlohmann::ordered_json v = nlohmann::ordered_json::object();
    for (const auto& [key, value] : m.viewpoints) v[key] = value;
    j["viewpoints"] = v;
  }
  j["config"] = m.config_yaml;
  return j.dump(2) + "\n";
}

SscDatasetManifest parseSscManifest(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file + ": not valid JSON: " + e.what());
  }
  auto field = [&](const nlohmann::json& o, const std::string& key,
                   const std::string& path) -> const nlohmann::json& {
    if (!o.is_object() || !o.contains(key)) {
      throw std::invalid_argument(file + ": missing field '" + path + "'");
    }
    return o.at(key);
  };
  SscDatasetManifest m;
  try {
    m.format_version = field(j, "format_version", "format_version").get<int>();
    if (m.format_version != kSscDatasetFormatVersion) {
      throw std::invalid_argument(file + ": format_version is " +
                                  std::to_string(m.format_version) + ", this build reads " +
                                  std::to_string(kSscDatasetFormatVersion) +
                                  " (regenerate the dataset with `foresight dataset`)");
    }
    m.grid_encoding_version = field(j, "grid_encoding_version", "grid_encoding_version").get<int>();
    if (m.grid_encoding_version != kSscGridEncodingVersion) {
      throw std::invalid_argument(file + ": grid_encoding_version is " +
                                  std::to_string(m.grid_encoding_version) +
                                  ", this build encodes version " +
                                  std::to_string(kSscGridEncodingVersion) +
                                  " (regenerate the dataset with `foresight dataset`)");
    }
    m.seed = field(j, "seed", "seed").get<uint64_t>();
    m.frames_per_scene = field(j, "frames_per_scene", "frames_per_scene").get<int>();
    m.voxel_size_m = field(j, "voxel_size_m", "voxel_size_m").get<double>();
    const auto& g = field(j, "grid_encoder", "grid_encoder");
    m.grid_encoder.truncation_m = field(g, "truncation_m", "grid_encoder.truncation_m").get<double>();
    m.grid_encoder.min_depth_m = field(g, "min_depth_m", "grid_encoder.min_depth_m").get<double>();
    m.grid_encoder.max_depth_m = field(g, "max_depth_m", "grid_encoder.max_depth_m").get<double>();
    m.config_yaml = field(j, "config", "config").get<std::string>();
    m.with_depth = field(j, "with_depth", "with_depth").get<bool>();
    if (m.with_depth) {
      const auto& k = field(j, "intrinsics", "intrinsics");
      m.intrinsics.width = field(k, "width", "intrinsics.width").get<int>();
      m.intrinsics.height = field(k, "height", "intrinsics.height").get<int>();
      m.intrinsics.fx = field(k, "fx", "intrinsics.fx").get<double>();
      m.intrinsics.fy = field(k, "fy", "intrinsics.fy").get<double>();
      m.intrinsics.cx = field(k, "cx", "intrinsics.cx").get<double>();
      m.intrinsics.cy = field(k, "cy", "intrinsics.cy").get<double>();
      const auto& enc = field(j, "encoder", "encoder");
      m.encoder.margin_m = field(enc, "margin_m", "encoder.margin_m").get<double>();
      m.encoder.min_depth_m = field(enc, "min_depth_m", "encoder.min_depth_m").get<double>();
      m.encoder.max_depth_m = field(enc, "max_depth_m", "encoder.max_depth_m").get<double>();
      m.encoder.sample_offset = field(enc, "sample_offset", "encoder.sample_offset").get<double>();
      try {
        m.intrinsics.validate("intrinsics");
        m.encoder.validate("encoder");
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(file + ": " + e.what());
      }
    }
    if (j.contains("viewpoints")) {
      const auto& v = j.at("viewpoints");
      if (!v.is_object()) throw std::invalid_argument(file + ": 'viewpoints' must be an object");
      for (auto it = v.begin(); it != v.end(); ++it) {
        m.viewpoints.emplace_back(it.key(), it.value().get<double>());
      }
    }
    const auto& scenes = field(j, "scenes", "scenes");
    if (!scenes.is_array()) throw std::invalid_argument(file + ": 'scenes' must be a list");
    for (size_t i = 0; i < scenes.size(); ++i) {
      const std::string p = "scenes[" + std::to_string(i) + "]";
      const auto& e = scenes[i];
      SscDatasetScene s;
      s.seed = field(e, "seed", p + ".seed").get<uint64_t>();
      s.preset = field(e, "preset", p + ".preset").get<std::string>();
      if (e.contains("size_scale")) s.size_scale = e.at("size_scale").get<double>();
      s.split = field(e, "split", p + ".split").get<std::string>();
      if (s.split != "train" && s.split != "val" && s.split != "test") {
        throw std::invalid_argument(file + ": " + p + ".split is '" + s.split +
                                    "'; allowed: train, val, test");
      }
      s.file = field(e, "file", p + ".file").get<std::string>();
      s.samples = field(e, "samples", p + ".samples").get<int>();
      s.crc32 = field(e, "crc32", p + ".crc32").get<uint32_t>();
      m.scenes.push_back(s);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file + ": wrong type of a field: " + e.what());
  }
  return m;
}

std::vector<SscSample> checkedShardSamples(const SscDatasetManifest& manifest,
                                           const SscDatasetScene& entry, const std::string& bytes,
                                           const std::string& name) {
  const uint32_t crc = crcOf(bytes);
  if (crc != entry.crc32) {
    throw std::invalid_argument(name + ": CRC-32 " + std::to_string(crc) +
                                " differs from the manifest's " + std::to_string(entry.crc32) +
                                " (file changed or damaged)");
  }
  std::vector<SscSample> samples = parseShard(bytes, name);
  if (int(samples.size()) != entry.samples) {
    throw std::invalid_argument(name + ": holds " + std::to_string(samples.size()) +
                                " samples, the manifest says " + std::to_string(entry.samples));
  }
  for (const SscSample& x : samples) {
    const bool has = x.depth.size() > 0;
    if (has != manifest.with_depth ||
        (has && (x.depth.width != manifest.intrinsics.width ||
                 x.depth.height != manifest.intrinsics.height))) {
      throw std::invalid_argument(
          name + ": sample " + std::to_string(x.frame) + " has a " +
          std::to_string(x.depth.width) + "x" + std::to_string(x.depth.height) +
          " depth image, the manifest says " +
          (manifest.with_depth ? std::to_string(manifest.intrinsics.width) + "x" +
                                     std::to_string(manifest.intrinsics.height)
                               : std::string("none (with_depth false)")));
    }
  }
  return samples;
}

}  // namespace foresight
