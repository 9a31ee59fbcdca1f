#include "foresight/io/map_io.h"

#include <stdexcept>

#include "foresight/mapping/map_serialization.h"
#include "foresight/common/atomic_file.h"

namespace foresight {

void writeTsdfMapFile(const std::filesystem::path& path, const TsdfMap& map) {
  writeFileAtomic(path, serializeTsdfMap(map));
}

TsdfMap readTsdfMapFile(const std::filesystem::path& path) {
  const std::string bytes = readInputFile(path);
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

void writePredictedMapPly(const std::filesystem::path& path, const PredictedMap& map) {
  std::string body;
  size_t n = 0;
  const double v = map.voxelSizeM();
  for (const Vec3i& b : map.layer().sortedBlockIndices()) {
    const auto* block = map.layer().block(b);
    for (int l = 0; l < kVoxelsPerBlock; ++l) {
      if (!block->voxels[size_t(l)].observed) continue;
      const Vec3i i = voxelOfLocal(b, l);
      const Vec3f c = voxelCenter(i, v).cast<float>();
      const uint8_t label = map.label(i);
      const Rgb color = semanticClassColor(SemanticClass(label));
      const float lo = block->voxels[size_t(l)].log_odds;
      body.append(reinterpret_cast<const char*>(c.data()), 3 * sizeof(float));
      body.push_back(char(color.r));
      body.push_back(char(color.g));
      body.push_back(char(color.b));
      body.append(reinterpret_cast<const char*>(&lo), sizeof(float));
      body.push_back(char(label));
      ++n;
    }
  }
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment Foresight predicted map (observed voxels)\n"
      "element vertex " + std::to_string(n) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nproperty float log_odds\nproperty uchar label\n"
      "end_header\n";
  writeFileAtomic(path, header + body);
}

}  // namespace foresight
