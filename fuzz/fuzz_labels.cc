// labels.json (tools/io/src/label_file.h): any bytes give labels of the 11 non-empty classes, or
// std::invalid_argument.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "label_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto labels = foresight::io::parseLabels(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    for (const auto& [name, e] : labels) {
      const int c = static_cast<int>(e.semantic_class);
      if (c <= 0 || c >= foresight::kNumSemanticClasses) std::abort();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
