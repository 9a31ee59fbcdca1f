#include "foresight/mapping/mesh_extraction.h"

#include <cmath>

namespace foresight {
namespace {

// Kuhn split of the unit cube (corner bits: x = 1, y = 2, z = 4) along the 0-7 diagonal.
constexpr int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                   {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

struct Corner {
  Vec3f p;
  float d;
  Rgb c;
};

void emitTriangle(const Corner& a, const Corner& b, const Corner& c, const Vec3f& towards_free,
                  ColoredTriangleMesh* out) {
  const int base = int(out->vertices.size());
  const Vec3f n = (b.p - a.p).cross(c.p - a.p);
  const bool flip = n.dot(towards_free) < 0.0f;
  out->vertices.push_back(a.p);
  out->vertices.push_back(flip ? c.p : b.p);
  out->vertices.push_back(flip ? b.p : c.p);
  out->colors.push_back(a.c);
  out->colors.push_back(flip ? c.c : b.c);
  out->colors.push_back(flip ? b.c : c.c);
  out->triangles.emplace_back(base, base + 1, base + 2);
}

Corner crossing(const Corner& i, const Corner& j) {
  const float t = i.d / (i.d - j.d);
  auto lerp = [t](uint8_t a, uint8_t b) { return uint8_t(float(a) + t * (float(b) - float(a)) + 0.5f); };
  return {i.p + t * (j.p - i.p), 0.0f, {lerp(i.c.r, j.c.r), lerp(i.c.g, j.c.g), lerp(i.c.b, j.c.b)}};
}

void tetrahedron(const Corner (&k)[4], float max_jump, ColoredTriangleMesh* out) {
  std::vector<int> in, outside;  // negative (inside the surface) and non-negative corners
  for (int i = 0; i < 4; ++i) (k[i].d < 0.0f ? in : outside).push_back(i);
  if (in.empty() || outside.empty()) return;
  // Along an edge of length l a distance field changes by at most l: a larger jump is two
  // surfaces seen from different sides (the back of an object next to free space seen past its
  // silhouette), not a crossing.
  for (int i : in) {
    for (int j : outside) {
      if (k[j].d - k[i].d > max_jump) return;
    }
  }
  Vec3f free_dir = Vec3f::Zero();
  for (int i : outside) free_dir += k[i].p;
  for (int i : in) free_dir -= k[i].p * (float(outside.size()) / float(in.size()));
  if (in.size() == 1 || outside.size() == 1) {
    const int lone = in.size() == 1 ? in[0] : outside[0];
    const std::vector<int>& others = in.size() == 1 ? outside : in;
    emitTriangle(crossing(k[lone], k[others[0]]), crossing(k[lone], k[others[1]]),
                 crossing(k[lone], k[others[2]]), free_dir, out);
    return;
  }
  // Two and two: a quad through the four crossed edges, as two triangles.
  const Corner a = crossing(k[in[0]], k[outside[0]]), b = crossing(k[in[0]], k[outside[1]]);
  const Corner c = crossing(k[in[1]], k[outside[1]]), d = crossing(k[in[1]], k[outside[0]]);
  emitTriangle(a, b, c, free_dir, out);
  emitTriangle(a, c, d, free_dir, out);
}

}  // namespace

ColoredTriangleMesh extractSurfaceMesh(const TsdfMap& map) {
  ColoredTriangleMesh out;
  const auto& layer = map.layer();
  const float v = float(map.config().voxel_size_m);
  // The longest tetrahedron edge is the cube diagonal; allow distances overestimated twice.
  const float max_jump = 2.0f * std::sqrt(3.0f) * v;
  CachedBlockAccess<TsdfVoxel> access(layer);
  for (const Vec3i& bi : layer.sortedBlockIndices()) {
    for (int local = 0; local < kVoxelsPerBlock; ++local) {
      const Vec3i base = voxelOfLocal(bi, local);
      Corner corners[8];
      bool complete = true, negative = false, positive = false;
      for (int c = 0; c < 8 && complete; ++c) {
        const Vec3i idx = base + Vec3i(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        const TsdfVoxel* vx = access.voxel(idx);
        if (!vx || map.stateOf(*vx) == VoxelState::kUnknown) {
          complete = false;
          break;
        }
        corners[c] = {(idx.cast<float>() + Vec3f::Constant(0.5f)) * v, vx->distance, vx->color};
        negative |= vx->distance < 0.0f;
        positive |= vx->distance >= 0.0f;
      }
      if (!complete || !negative || !positive) continue;
      for (const auto& t : kTetrahedra) {
        const Corner k[4] = {corners[t[0]], corners[t[1]], corners[t[2]], corners[t[3]]};
        tetrahedron(k, max_jump, &out);
      }
    }
  }
  return out;
}

}  // namespace foresight
