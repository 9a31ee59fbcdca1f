// The weight-file archive check (inference/src/weight_archive.h) that runs on a file's bytes
// before libtorch sees them: only std::invalid_argument may leave it, never a read outside the
// bytes.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "weight_archive.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    foresight::verifyZipArchive(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.pt");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
