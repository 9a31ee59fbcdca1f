// Replay voxel files (replay_voxels.bin, tools/pipeline/replay.h), read by `foresight view`.
// The bytes are the file as they are; only std::invalid_argument may leave the reader, and what
// it accepts must write back to the same bytes.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "foresight/pipeline/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const foresight::ReplayVoxels v = foresight::parseReplayVoxels(bytes, "fuzz.bin");
    if (foresight::serializeReplayVoxels(v) != bytes) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
