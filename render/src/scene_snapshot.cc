#include "foresight/render/scene_snapshot.h"

#include <cmath>

namespace foresight {

std::vector<ColoredMesh> sceneMeshes(const Scene& scene, bool class_colors, bool skip_ceiling) {
  std::vector<ColoredMesh> out;
  for (const auto& o : scene.objects) {
    if (skip_ceiling && o.semantic_class == SemanticClass::kCeiling) continue;
    out.push_back({&o.mesh, class_colors ? semanticClassColor(o.semantic_class) : o.color});
  }
  return out;
}

RenderedImage renderSceneTopDown(OffscreenRenderer& renderer, const Scene& scene, int width_px) {
  const RenderView view = RenderView::topDown(scene.bounds, width_px);
  RenderedImage img = renderer.render(sceneMeshes(scene, true, true), view);
  drawPoseMarker(view, scene.T_W_start, {220, 0, 0}, &img.color);
  return img;
}

void drawPoseMarker(const RenderView& view, const Transform& T_W_B, Rgb color, ColorImage* image) {
  const Transform T_C_W = view.T_W_C.inverse();
  const double s = view.ortho_m_per_px;
  auto toPixel = [&](const Vec3d& p_W) {
    const Vec3d p_C = T_C_W * p_W;
    return Vec2d(p_C.x() / s + view.intrinsics.cx, p_C.y() / s + view.intrinsics.cy);
  };
  auto plot = [&](int u, int v) {
    if (u >= 0 && v >= 0 && u < image->width && v < image->height) image->at(u, v) = color;
  };
  const Vec2d c = toPixel(T_W_B.translation());
  const int r = std::max(3, int(0.15 / s));
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      if (du * du + dv * dv <= r * r) plot(int(c.x()) + du, int(c.y()) + dv);
    }
  }
  const Vec2d tip = toPixel(T_W_B * Vec3d(0.5, 0, 0));
  const int steps = int((tip - c).norm()) + 1;
  for (int k = 0; k <= steps; ++k) {
    const Vec2d p = c + (tip - c) * (double(k) / steps);
    for (int w = -1; w <= 1; ++w) {
      plot(int(p.x()) + w, int(p.y()));
      plot(int(p.x()), int(p.y()) + w);
    }
  }
}

}  // namespace foresight
