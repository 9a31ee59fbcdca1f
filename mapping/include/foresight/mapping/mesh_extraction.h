#pragma once
/// Surface extraction from the TSDF: the zero level set by marching tetrahedra (each cube of 8
/// voxel centres split into 6 tetrahedra along its diagonal, a conforming split, so the mesh is
/// closed across cubes). Chosen over marching cubes because its 16 cases are derived in a few
/// lines instead of a 256-entry table; it gives about twice the triangles.
#include <vector>

#include "foresight/mapping/tsdf_map.h"

namespace foresight {

struct ColoredTriangleMesh {
  std::vector<Vec3f> vertices;  ///< world frame
  std::vector<Rgb> colors;      ///< one per vertex
  std::vector<Eigen::Vector3i> triangles;
};

/// Triangles where the distance changes sign between observed voxels, oriented with their
/// normal towards free space (positive distance).
ColoredTriangleMesh extractSurfaceMesh(const TsdfMap& map);

}  // namespace foresight
