#include "foresight/io/map_snapshot.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace foresight {
namespace {

constexpr int kHeightBins = 16;

Rgb heightColor(int bin) {
  // Blue (low) → green → yellow → red (high).
  const double t = double(bin) / (kHeightBins - 1);
  auto ch = [](double v) { return uint8_t(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); };
  return {ch(1.5 - std::abs(4 * t - 3)), ch(1.5 - std::abs(4 * t - 2)), ch(1.5 - std::abs(4 * t - 1))};
}

void addTopQuad(TriangleMesh* m, const Vec3i& i, double v) {
  const float x0 = float(i.x() * v), y0 = float(i.y() * v), z = float((i.z() + 1) * v);
  const float x1 = float((i.x() + 1) * v), y1 = float((i.y() + 1) * v);
  const int b = int(m->vertices.size());
  m->vertices.insert(m->vertices.end(), {Vec3f(x0, y0, z), Vec3f(x1, y0, z), Vec3f(x1, y1, z),
                                         Vec3f(x0, y1, z)});
  m->triangles.emplace_back(b, b + 1, b + 2);
  m->triangles.emplace_back(b, b + 2, b + 3);
}

}  // namespace

RenderedImage renderVoxelMapTopDown(OffscreenRenderer& renderer, const VoxelStateQuery& map,
                                    const VoxelBox& box, double voxel_size_m, const Aabb& region,
                                    int width_px, double max_height_m, VoxelColoring coloring) {
  const int bins = coloring == VoxelColoring::kClass ? kNumSemanticClasses : kHeightBins;
  std::vector<TriangleMesh> meshes(static_cast<size_t>(bins));
  const double z_lo = box.origin.z() * voxel_size_m;
  const double z_hi = std::max(z_lo + voxel_size_m, std::min(max_height_m, (box.origin.z() + box.dims.z()) * voxel_size_m));
  for (int64_t l = 0; l < box.count(); ++l) {
    const Vec3i i = box.fromLinear(l);
    if (i.z() * voxel_size_m >= max_height_m) continue;
    if (map.state(i) != VoxelState::kOccupied) continue;
    int bin;
    if (coloring == VoxelColoring::kClass) {
      const uint8_t c = map.label(i);
      if (c == uint8_t(SemanticClass::kCeiling)) continue;
      bin = c < kNumSemanticClasses ? int(c) : int(SemanticClass::kObjects);
    } else {
      bin = std::clamp(int((i.z() * voxel_size_m - z_lo) / (z_hi - z_lo) * kHeightBins), 0,
                       kHeightBins - 1);
    }
    addTopQuad(&meshes[size_t(bin)], i, voxel_size_m);
  }
  std::vector<ColoredMesh> colored;
  for (int b = 0; b < bins; ++b) {
    if (meshes[size_t(b)].triangles.empty()) continue;
    colored.push_back({&meshes[size_t(b)], coloring == VoxelColoring::kClass
                                               ? semanticClassColor(SemanticClass(b))
                                               : heightColor(b)});
  }
  return renderer.render(colored, RenderView::topDown(region, width_px));
}

void tintExplorableTopDown(const RenderView& view, const GroundTruth& gt, Rgb color, double alpha,
                           ColorImage* image) {
  const VoxelBox& box = gt.occupancy.box;
  const double voxel = gt.occupancy.voxel_size_m;
  const Vec3i n = box.dims;
  std::vector<uint8_t> column(size_t(n.x()) * size_t(n.y()), 0);
  for (int x = 0; x < n.x(); ++x) {
    for (int y = 0; y < n.y(); ++y) {
      for (int z = 0; z < n.z() && !column[size_t(x) * size_t(n.y()) + size_t(y)]; ++z) {
        column[size_t(x) * size_t(n.y()) + size_t(y)] =
            gt.explorableAt(box.origin + Vec3i(x, y, z)) == Explorable::kFree;
      }
    }
  }
  const double s = view.ortho_m_per_px;
  for (int v = 0; v < image->height; ++v) {
    for (int u = 0; u < image->width; ++u) {
      const Vec3d p_W = view.T_W_C * Vec3d((u + 0.5 - view.intrinsics.cx) * s,
                                           (v + 0.5 - view.intrinsics.cy) * s, 0.0);
      const int x = int(std::floor(p_W.x() / voxel)) - box.origin.x();
      const int y = int(std::floor(p_W.y() / voxel)) - box.origin.y();
      if (x < 0 || y < 0 || x >= n.x() || y >= n.y()) continue;
      if (!column[size_t(x) * size_t(n.y()) + size_t(y)]) continue;
      Rgb& px = image->at(u, v);
      auto mix = [&](uint8_t a, uint8_t b) { return uint8_t(std::lround((1 - alpha) * a + alpha * b)); };
      px = {mix(px.r, color.r), mix(px.g, color.g), mix(px.b, color.b)};
    }
  }
}

void drawPathTopDown(const RenderView& view, const std::vector<Vec3d>& points_W, Rgb color,
                     ColorImage* image) {
  const Transform T_C_W = view.T_W_C.inverse();
  const double s = view.ortho_m_per_px;
  auto toPixel = [&](const Vec3d& p_W) {
    const Vec3d p_C = T_C_W * p_W;
    return Vec2d(p_C.x() / s + view.intrinsics.cx, p_C.y() / s + view.intrinsics.cy);
  };
  for (size_t k = 1; k < points_W.size(); ++k) {
    const Vec2d a = toPixel(points_W[k - 1]), b = toPixel(points_W[k]);
    const int steps = int((b - a).norm()) + 1;
    for (int j = 0; j <= steps; ++j) {
      const Vec2d p = a + (b - a) * (double(j) / steps);
      for (int du = -1; du <= 1; ++du) {
        for (int dv = -1; dv <= 1; ++dv) {
          const int u = int(p.x()) + du, v = int(p.y()) + dv;
          if (u >= 0 && v >= 0 && u < image->width && v < image->height) image->at(u, v) = color;
        }
      }
    }
  }
}

}  // namespace foresight
