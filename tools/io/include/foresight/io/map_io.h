#pragma once
/// Map files: the measured map in its checksummed binary format and its surface as a coloured
/// binary PLY. Written atomically; read errors name the file.
#include <filesystem>

#include "foresight/mapping/mesh_extraction.h"
#include "foresight/mapping/predicted_map.h"
#include "foresight/mapping/tsdf_map.h"

namespace foresight {

void writeTsdfMapFile(const std::filesystem::path& path, const TsdfMap& map);
/// Throws std::invalid_argument("<path>: <what is wrong>") for a missing, corrupt, truncated or
/// foreign file.
TsdfMap readTsdfMapFile(const std::filesystem::path& path);

/// Binary little-endian PLY with per-vertex colours.
void writeColoredMeshPly(const std::filesystem::path& path, const ColoredTriangleMesh& mesh);

/// The predicted map's observed voxels as a binary little-endian PLY point cloud: voxel centre,
/// class colour, and the properties `log_odds` (float) and `label` (uchar, SemanticClass;
/// 0 for free voxels), in block order.
void writePredictedMapPly(const std::filesystem::path& path, const PredictedMap& map);

}  // namespace foresight
