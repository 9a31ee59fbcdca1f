// The one perception step (camera → TSDF → scene completion at its rate → predicted maps) and the
// rate scheduler every loop shares.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/mapping/map_serialization.h"
#include "foresight/io/scene_io.h"
#include "foresight/pipeline/episode.h"
#include "foresight/pipeline/perception.h"
#include "foresight/pipeline/rate_schedule.h"
#include "foresight/scenes/house_generator.h"
#include "test_paths.h"

namespace foresight {
namespace {

TEST(RateSchedule, IsDueOncePerPeriodAtTheFirstLoopTimePastIt) {
  RateSchedule every_second(1.0);
  std::vector<int> due;
  for (int k = 0; k <= 35; ++k) {
    if (every_second.due(k * 0.1)) due.push_back(k);  // k · 0.1 is inexact: 1 ns of slack
  }
  EXPECT_EQ(due, (std::vector<int>{0, 10, 20, 30}));
  // A period that is not a multiple of the loop's: due at the first step past each time.
  RateSchedule odd(0.25, 0.25);
  due.clear();
  for (int k = 0; k <= 10; ++k) {
    if (odd.due(k * 0.1)) due.push_back(k);
  }
  EXPECT_EQ(due, (std::vector<int>{3, 5, 8, 10}));
}

ForesightConfig smallCameraConfig() {
  ForesightConfig c;
  c.scene.generator.preset = HousePreset::kApartment;
  c.camera.intrinsics = CameraIntrinsics::fromHorizontalFov(160, 120, M_PI / 2);
  c.camera.num_threads = 1;
  c.mapping.integrator.num_threads = 1;
  c.seed = 5;
  return c;
}

TEST(Perception, EachStepRendersAndIntegratesExactlyAsAHandWrittenLoop) {
  const ForesightConfig c = smallCameraConfig();
  const Scene scene = generateHouse(c.scene.generator, 1);
  TsdfMap measured(c.mapping.mapConfig(c.ground_truth.voxel_size_m));
  Perception perception(scene, c, &measured, nullptr, {});
  // The reference: the camera and the integrator called by hand with the same seeds.
  TsdfMap reference(c.mapping.mapConfig(c.ground_truth.voxel_size_m));
  const RgbdCamera camera(scene, c.camera);
  const ProjectiveTsdfIntegrator integrator(c.mapping.integrator, c.camera.intrinsics);
  RgbdFrame frame;
  for (int k = 0; k < 4; ++k) {
    Transform T_W_B = scene.T_W_start;
    T_W_B.linear() = T_W_B.linear() * Eigen::AngleAxisd(0.4 * k, Vec3d::UnitZ()).toRotationMatrix();
    EXPECT_FALSE(perception.step(T_W_B, 0.1 * k, k));  // no predictor: never runs a model
    camera.renderInto(T_W_B * c.camera.T_B_C, c.seed, uint64_t(k), &frame);
    frame.time_s = 0.1 * k;
    integrator.integrate(frame, &reference);
    EXPECT_EQ(perception.frame().depth.data, frame.depth.data) << "frame " << k;
    EXPECT_EQ(perception.frame().time_s, frame.time_s);
  }
  EXPECT_GT(measured.layer().numBlocks(), 0u);
  EXPECT_EQ(serializeTsdfMap(measured), serializeTsdfMap(reference));
  EXPECT_EQ(perception.sscRuns(), 0);
}

TEST(Episode, AStartPoseTouchingGeometryIsRefusedBeforeItRuns) {
  // Before: the episode ran, recorded "collision after 0.0 s" and exited 0.
  ForesightConfig c;
  c.scene.generator.preset = HousePreset::kApartment;
  Scene scene = resolveScene(c.scene);
  const SceneObject* wall = nullptr;
  for (const auto& o : scene.objects) {
    if (o.semantic_class == SemanticClass::kWall) wall = &o;
  }
  ASSERT_NE(wall, nullptr);
  // 8.5 cm in front of a wall's long face at 1.2 m: outside every occupied voxel (the cube a
  // surface passes through), inside the 0.1 m collision sphere.
  Vec3d p = Vec3d::Constant(std::nan(""));
  double best_area = 0;
  const Aabb body = wall->mesh.bounds();
  for (const auto& t : wall->mesh.triangles) {
    const Vec3d a = wall->mesh.vertices[t[0]].cast<double>(), b = wall->mesh.vertices[t[1]].cast<double>(),
                c3 = wall->mesh.vertices[t[2]].cast<double>();
    const Vec3d cross = (b - a).cross(c3 - a);
    const Vec3d n = cross.normalized();
    if (std::abs(n.z()) > 1e-6 || cross.norm() <= best_area) continue;
    Vec3d q = (a + b + c3) / 3.0 + 0.085 * n;
    q.z() = 1.2;
    if (body.contains(q)) q -= 2 * 0.085 * n;  // the side away from the wall's body
    best_area = cross.norm();
    p = q;
  }
  ASSERT_TRUE(p.allFinite());
  scene.T_W_start.translation() = p;
  test::TempDir tmp;
  saveScene(scene, tmp.path() / "scene");
  c.scene.file = (tmp.path() / "scene" / "scene.yaml").string();
  const std::string message = test::invalidArgumentMessage([&] { Episode e(c); });
  EXPECT_NE(message.find("the start pose"), std::string::npos) << message;
  EXPECT_NE(message.find("touches '" + wall->name + "'"), std::string::npos) << message;
  EXPECT_NE(message.find("simulator.vehicle.collision_radius_m"), std::string::npos) << message;
  // The generated start is clear.
  ForesightConfig ok;
  ok.scene.generator.preset = HousePreset::kApartment;
  EXPECT_NO_THROW(Episode e(ok));
}

}  // namespace
}  // namespace foresight
