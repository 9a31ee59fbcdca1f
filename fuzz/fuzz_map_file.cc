// Map files (mapping/map_serialization.h). The first byte picks how the rest is used:
//   even: the bytes are a map file as they are (the checksum stops nearly all of them);
//   odd:  a small valid map is built, the rest of the input overwrites bytes of its body as
//         (offset, value) pairs, and the checksum is recomputed, so the content checks behind
//         the checksum (block indices, voxel values, counts) are what gets fuzzed.
// Either way only std::invalid_argument may leave the reader.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "foresight/mapping/map_serialization.h"

namespace {

const std::string& validMap() {
  static const std::string bytes = [] {
    foresight::TsdfMap m{foresight::TsdfMapConfig{}};
    for (int i = 0; i < 20; ++i) {
      foresight::TsdfVoxel& v = m.layer().allocateVoxel(foresight::Vec3i(3 * i, -i, 2 * i - 9));
      v.distance = 0.01f * float(i - 10);
      v.weight = 1.0f + float(i);
    }
    return foresight::serializeTsdfMap(m);
  }();
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::string bytes;
  if (data[0] % 2 == 0) {
    bytes.assign(reinterpret_cast<const char*>(data + 1), size - 1);
  } else {
    bytes = validMap();
    const size_t body = bytes.size() - 8;
    for (size_t i = 1; i + 4 < size; i += 5) {
      uint32_t offset = 0;
      std::memcpy(&offset, data + i, 4);
      // The header and first block are where the structure is: favour them.
      const size_t at = (offset & 1u) ? (offset >> 1) % 256 : (offset >> 1) % body;
      if (at < body) bytes[at] = char(data[i + 4]);
    }
    const uint64_t h = foresight::fnv1a64(bytes.data(), body);
    std::memcpy(bytes.data() + body, &h, 8);
  }
  try {
    foresight::deserializeTsdfMap(bytes);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
