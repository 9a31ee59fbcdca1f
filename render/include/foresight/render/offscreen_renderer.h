#pragma once
/// Offscreen OpenGL renderer on OSMesa (llvmpipe): no display, no X. Draws coloured triangle
/// meshes from a perspective camera or an orthographic top-down view, and returns the colour
/// image and the camera-frame depth of every pixel (an independent check of the Embree camera).
#include <memory>
#include <vector>

#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/image.h"
#include "foresight/scenes/scene.h"

namespace foresight {

/// A mesh to draw with one colour (world coordinates).
struct ColoredMesh {
  const TriangleMesh* mesh = nullptr;
  Rgb color;
};

struct RenderView {
  enum class Projection { kPerspective, kOrthographic };
  Projection projection = Projection::kPerspective;
  /// Image size and, for perspective, the pinhole model (optical frame: z forward, y down).
  CameraIntrinsics intrinsics;
  /// Optical camera frame in the world.
  Transform T_W_C = Transform::Identity();
  /// Orthographic only: metres per pixel.
  double ortho_m_per_px = 0.02;
  double near_m = 0.05;
  double far_m = 50.0;

  /// A view straight down onto `region` (x right, world +y up in the image), sized to fit it in
  /// `width_px` pixels wide.
  static RenderView topDown(const Aabb& region, int width_px);
};

struct RenderedImage {
  ColorImage color;
  /// Camera-frame z of the nearest surface per pixel, 0 where nothing was drawn.
  DepthImage depth;
};

class OffscreenRenderer {
 public:
  /// Creates an OSMesa GL 3.3 core context. Throws std::runtime_error if OSMesa cannot.
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Flat-shaded colours (a light from the camera for perspective views, from above for
  /// orthographic ones) on a `background` colour.
  RenderedImage render(const std::vector<ColoredMesh>& meshes, const RenderView& view,
                       Rgb background = {255, 255, 255});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foresight
