// PLY meshes (tools/io/ply_reader.h): any bytes give a mesh whose indices are in range and whose
// vertices are finite, or std::invalid_argument; anything else (a crash, another exception, a
// hang, a leak) is a finding.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "foresight/io/ply_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const foresight::TriangleMesh m =
        foresight::io::parsePly(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ply");
    for (const auto& v : m.vertices) {
      if (!v.allFinite()) std::abort();
    }
    for (const auto& t : m.triangles) {
      if ((t.array() < 0).any() || (t.array() >= int(m.vertices.size())).any()) std::abort();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
