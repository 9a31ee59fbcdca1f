// replay_voxels.bin (replay.h): the replay's voxels and their first times, written with a
// record and read by `foresight view`. Its own file so the fuzz harness compiles only this.
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "foresight/common/semantic_class.h"
#include "foresight/pipeline/replay.h"

namespace foresight {
namespace {

constexpr char kMagic[4] = {'F', 'S', 'R', 'V'};
constexpr uint32_t kVersion = 1;

template <typename T>
void put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

struct Reader {
  const std::string& bytes;
  const std::string& file;
  size_t at = 0;
  template <typename T>
  T get(const char* what) {
    if (bytes.size() - at < sizeof(T)) {
      throw std::invalid_argument(file + ": truncated at byte " + std::to_string(at) + " (" +
                                  what + ")");
    }
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
};

}  // namespace

std::string serializeReplayVoxels(const ReplayVoxels& v) {
  std::string out(kMagic, 4);
  put(&out, kVersion);
  put(&out, double(v.voxel_size_m));
  put(&out, uint64_t(v.measured.size()));
  put(&out, uint64_t(v.predicted.size()));
  for (const auto& m : v.measured) {
    for (int k = 0; k < 3; ++k) put(&out, int32_t(m.voxel[k]));
    put(&out, m.time_s);
  }
  for (const auto& p : v.predicted) {
    for (int k = 0; k < 3; ++k) put(&out, int32_t(p.voxel[k]));
    put(&out, p.time_s);
    put(&out, p.log_odds);
    put(&out, p.label);
  }
  return out;
}

ReplayVoxels parseReplayVoxels(const std::string& bytes, const std::string& file) {
  if (bytes.size() < 4 || std::memcmp(bytes.data(), kMagic, 4) != 0) {
    throw std::invalid_argument(file + ": not a replay voxel file (no 'FSRV' magic)");
  }
  Reader r{bytes, file, 4};
  const uint32_t version = r.get<uint32_t>("version");
  if (version != kVersion) {
    throw std::invalid_argument(file + ": version " + std::to_string(version) + ", this build reads 1");
  }
  ReplayVoxels v;
  v.voxel_size_m = r.get<double>("voxel size");
  if (!(v.voxel_size_m > 0 && v.voxel_size_m < 10)) {
    throw std::invalid_argument(file + ": voxel size out of range");
  }
  const uint64_t nm = r.get<uint64_t>("count"), np = r.get<uint64_t>("count");
  const uint64_t left = bytes.size() - r.at;
  if (nm > left / 16 || np > left / 21 || nm * 16 + np * 21 != left) {
    throw std::invalid_argument(file + ": its counts (" + std::to_string(nm) + " measured, " +
                                std::to_string(np) + " predicted voxels) do not match its size");
  }
  auto finiteTime = [&](float t) {
    if (!std::isfinite(t) || t < 0) throw std::invalid_argument(file + ": a voxel time is not a finite time");
    return t;
  };
  v.measured.resize(nm);
  for (auto& m : v.measured) {
    for (int k = 0; k < 3; ++k) m.voxel[k] = r.get<int32_t>("voxel");
    m.time_s = finiteTime(r.get<float>("time"));
  }
  v.predicted.resize(np);
  for (auto& p : v.predicted) {
    for (int k = 0; k < 3; ++k) p.voxel[k] = r.get<int32_t>("voxel");
    p.time_s = finiteTime(r.get<float>("time"));
    p.log_odds = r.get<float>("log-odds");
    p.label = r.get<uint8_t>("label");
    if (!std::isfinite(p.log_odds)) throw std::invalid_argument(file + ": a log-odds is not finite");
    if (p.label >= kNumSemanticClasses) throw std::invalid_argument(file + ": a label is not a class");
  }
  return v;
}

}  // namespace foresight
