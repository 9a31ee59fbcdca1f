#include "foresight/mapping/map_serialization.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace foresight {
namespace {

constexpr char kMagic[8] = {'F', 'S', 'T', 'S', 'D', 'F', '\0', '\1'};
// Version 1 held distance, weight and colour; version 2 adds the hit count.
constexpr size_t kVoxelBytesV1 = 4 + 4 + 3;
constexpr size_t kVoxelBytes = kVoxelBytesV1 + 1;

template <typename T>
void put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

class Reader {
 public:
  Reader(const std::string& b, size_t end) : b_(b), end_(end) {}
  template <typename T>
  T get(const char* what) {
    if (pos_ + sizeof(T) > end_) throw std::invalid_argument(std::string("truncated in ") + what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  size_t pos() const { return pos_; }

 private:
  const std::string& b_;
  size_t end_, pos_ = 0;
};

}  // namespace

uint64_t fnv1a64(const char* data, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= uint8_t(data[i]);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string serializeTsdfMap(const TsdfMap& map) {
  std::string out(kMagic, sizeof(kMagic));
  put(&out, kTsdfFormatVersion);
  put(&out, map.config().voxel_size_m);
  put(&out, map.config().truncation_m);
  put(&out, map.config().min_weight);
  put(&out, map.config().occupied_distance_m);
  const auto blocks = map.layer().sortedBlockIndices();
  put(&out, uint64_t(blocks.size()));
  out.reserve(out.size() + blocks.size() * (12 + kVoxelsPerBlock * kVoxelBytes) + 8);
  for (const Vec3i& b : blocks) {
    put(&out, int32_t(b.x()));
    put(&out, int32_t(b.y()));
    put(&out, int32_t(b.z()));
    for (const TsdfVoxel& v : map.layer().block(b)->voxels) {
      put(&out, v.distance);
      put(&out, v.weight);
      put(&out, v.color.r);
      put(&out, v.color.g);
      put(&out, v.color.b);
      put(&out, v.hits);
    }
  }
  put(&out, fnv1a64(out.data(), out.size()));
  return out;
}

TsdfMap deserializeTsdfMap(const std::string& bytes) {
  if (bytes.size() < sizeof(kMagic) + 8 || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw std::invalid_argument("not a Foresight TSDF map (bad magic)");
  }
  const size_t body = bytes.size() - 8;
  uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, 8);
  Reader r(bytes, body);
  r.get<std::array<char, 8>>("magic");
  const uint32_t version = r.get<uint32_t>("version");
  if (version != 1 && version != kTsdfFormatVersion) {
    throw std::invalid_argument("format version " + std::to_string(version) +
                                ", this build reads versions 1 to " +
                                std::to_string(kTsdfFormatVersion));
  }
  const size_t voxel_bytes = version == 1 ? kVoxelBytesV1 : kVoxelBytes;
  if (fnv1a64(bytes.data(), body) != stored) {
    throw std::invalid_argument("checksum mismatch (corrupt or truncated file)");
  }
  TsdfMapConfig c;
  c.voxel_size_m = r.get<double>("header");
  c.truncation_m = r.get<double>("header");
  c.min_weight = r.get<double>("header");
  c.occupied_distance_m = r.get<double>("header");
  try {
    c.validate("map header");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("implausible header: ") + e.what());
  }
  const uint64_t n = r.get<uint64_t>("header");
  if (n > (body - r.pos()) / (12 + kVoxelsPerBlock * voxel_bytes) + 1) {
    throw std::invalid_argument("block count exceeds the file size");
  }
  TsdfMap map(c);
  // A valid checksum says the bytes are the writer's, not that the writer was sane: the content
  // is checked as well (a hand-edited or foreign-built file).
  const double block_m = c.voxel_size_m * kBlockSizeVoxels;
  for (uint64_t i = 0; i < n; ++i) {
    Vec3i b;
    b.x() = r.get<int32_t>("block index");
    b.y() = r.get<int32_t>("block index");
    b.z() = r.get<int32_t>("block index");
    const std::string name = "block " + std::to_string(i) + " (" + std::to_string(b.x()) + ", " +
                             std::to_string(b.y()) + ", " + std::to_string(b.z()) + ")";
    if ((b.cast<double>().array().abs() * block_m > kMaxMapCoordinateM).any()) {
      throw std::invalid_argument(name + " lies farther than " +
                                  std::to_string(int(kMaxMapCoordinateM)) + " m from the origin");
    }
    if (map.layer().block(b)) throw std::invalid_argument(name + " appears twice");
    auto* block = map.layer().allocateBlock(b);
    for (int l = 0; l < kVoxelsPerBlock; ++l) {
      TsdfVoxel& v = block->voxels[size_t(l)];
      v.distance = r.get<float>("voxels");
      v.weight = r.get<float>("voxels");
      v.color.r = r.get<uint8_t>("voxels");
      v.color.g = r.get<uint8_t>("voxels");
      v.color.b = r.get<uint8_t>("voxels");
      if (version >= 2) v.hits = r.get<uint8_t>("voxels");
      if (!std::isfinite(v.distance) || !std::isfinite(v.weight) || v.weight < 0.0f) {
        throw std::invalid_argument(name + " voxel " + std::to_string(l) + ": distance " +
                                    std::to_string(v.distance) + ", weight " +
                                    std::to_string(v.weight) +
                                    " (both must be finite, the weight not negative)");
      }
    }
  }
  if (r.pos() != body) throw std::invalid_argument("trailing bytes after the last block");
  return map;
}

}  // namespace foresight
