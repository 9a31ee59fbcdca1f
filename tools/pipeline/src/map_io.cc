#include "foresight/pipeline/map_io.h"

#include <stdexcept>

#include "foresight/mapping/map_serialization.h"
#include "foresight/pipeline/atomic_file.h"

namespace foresight {

void writeTsdfMapFile(const std::filesystem::path& path, const TsdfMap& map) {
  writeFileAtomic(path, serializeTsdfMap(map));
}

TsdfMap readTsdfMapFile(const std::filesystem::path& path) {
  std::string bytes;
  try {
    bytes = readFile(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  try {
    return deserializeTsdfMap(bytes);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path.string() + ": " + e.what());
  }
}

void writeColoredMeshPly(const std::filesystem::path& path, const ColoredTriangleMesh& mesh) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment Foresight measured map surface\n"
                    "element vertex " + std::to_string(mesh.vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                    "element face " + std::to_string(mesh.triangles.size()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + mesh.vertices.size() * 15 + mesh.triangles.size() * 13);
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    out.append(reinterpret_cast<const char*>(mesh.vertices[i].data()), 3 * sizeof(float));
    const Rgb c = mesh.colors[i];
    out.push_back(char(c.r));
    out.push_back(char(c.g));
    out.push_back(char(c.b));
  }
  for (const auto& t : mesh.triangles) {
    out.push_back(char(3));
    out.append(reinterpret_cast<const char*>(t.data()), 3 * sizeof(int));
  }
  writeFileAtomic(path, out);
}

}  // namespace foresight
