// Two independent renderers of the same view: OSMesa's rasteriser and the Embree ray caster.
#include <gtest/gtest.h>

#include "foresight/common/random.h"
#include "foresight/render/scene_snapshot.h"
#include "foresight/scenes/house_generator.h"
#include "foresight/scenes/primitives.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight {
namespace {

TEST(OffscreenRenderer, DepthAgreesWithEmbreeInGeneratedHouses) {
  OffscreenRenderer renderer;
  for (HousePreset preset : {HousePreset::kApartment, HousePreset::kHouse}) {
    const Scene scene = generateHouse(HouseGeneratorConfig{preset}, 4);
    RgbdCameraConfig cfg;
    cfg.noise.enabled = false;
    const RgbdCamera camera(scene, cfg);
    Rng rng(21);
    for (int k = 0; k < 4; ++k) {
      const Room& room = scene.rooms[size_t(k) % scene.rooms.size()];
      Transform T_W_B = Transform::Identity();
      T_W_B.translation() = Vec3d(rng.uniform(room.interior.min.x() + 0.4, room.interior.max.x() - 0.4),
                                  rng.uniform(room.interior.min.y() + 0.4, room.interior.max.y() - 0.4),
                                  rng.uniform(0.9, 1.7));
      T_W_B.linear() =
          Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3d::UnitZ()).toRotationMatrix();
      const Transform T_W_C = T_W_B * cfg.T_B_C;
      const RgbdFrame frame = camera.render(T_W_C, 0, 0);
      RenderView view;
      view.intrinsics = cfg.intrinsics;
      view.T_W_C = T_W_C;
      view.far_m = cfg.max_depth_m;
      const RenderedImage gl = renderer.render(sceneMeshes(scene, false, false), view);
      int agree = 0, both = 0;
      for (size_t i = 0; i < frame.depth.size(); ++i) {
        const float e = frame.depth.data[i], g = gl.depth.data[i];
        if (e <= 0 && g <= 0) {
          ++agree;
          continue;
        }
        ++both;
        agree += std::abs(e - g) <= 0.01f;
      }
      const double fraction = double(agree) / double(frame.depth.size());
      EXPECT_GE(fraction, 0.99) << "preset " << housePresetName(preset) << " view " << k;
      EXPECT_GT(both, int(frame.depth.size()) / 2) << "the view must see the house";
    }
  }
}

TEST(OffscreenRenderer, TopDownDepthIsHeightBelowTheCamera) {
  Scene s;
  s.name = "steps";
  for (int i = 0; i < 3; ++i) {
    SceneObject o;
    o.name = "step" + std::to_string(i);
    o.semantic_class = SemanticClass::kFurniture;
    Aabb b;
    b.min = Vec3d(i * 1.0, 0, 0);
    b.max = Vec3d(i * 1.0 + 1.0, 1.0, 0.5 * (i + 1));
    o.mesh = makeBox(b);
    s.objects.push_back(o);
  }
  s.bounds.min = Vec3d(0, 0, 0);
  s.bounds.max = Vec3d(3, 1, 1.5);
  OffscreenRenderer renderer;
  const RenderView view = RenderView::topDown(s.bounds, 300);
  const RenderedImage img = renderer.render(sceneMeshes(s, true, false), view);
  const double cam_z = view.T_W_C.translation().z();
  const Transform T_C_W = view.T_W_C.inverse();
  for (int i = 0; i < 3; ++i) {
    const Vec3d p_C = T_C_W * Vec3d(i + 0.5, 0.5, 0.0);
    const int u = int(p_C.x() / view.ortho_m_per_px + view.intrinsics.cx);
    const int v = int(p_C.y() / view.ortho_m_per_px + view.intrinsics.cy);
    EXPECT_NEAR(img.depth.at(u, v), cam_z - 0.5 * (i + 1), 1e-4) << "step " << i;
    const Rgb c = img.color.at(u, v);
    EXPECT_FALSE(c.r == 255 && c.g == 255 && c.b == 255) << "step drawn";
  }
  EXPECT_EQ(img.depth.at(0, 0), 0.0f) << "the margin shows background";
}

}  // namespace
}  // namespace foresight
