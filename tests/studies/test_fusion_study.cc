// The fusion study's parts that need no network: the scripted tour, plots and map snapshots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "foresight/io/map_snapshot.h"
#include "foresight/io/plot.h"
#include "foresight/studies/scripted_tour.h"
#include "foresight/scenes/house_generator.h"
#include "test_paths.h"

namespace foresight {
namespace {

// Distance from p to the nearest occupied ground-truth voxel cube within `reach` voxels, by
// brute force (1e9 if none).
double clearanceToOccupied(const GroundTruth& gt, const Vec3d& p, int reach) {
  const double v = gt.occupancy.voxel_size_m;
  const Vec3i c = voxelIndexOf(p, v);
  double best = 1e9;
  for (int x = -reach; x <= reach; ++x) {
    for (int y = -reach; y <= reach; ++y) {
      for (int z = -reach; z <= reach; ++z) {
        const Vec3i i = c + Vec3i(x, y, z);
        if (!gt.occupancy.isOccupied(i)) continue;
        const Vec3d lo = i.cast<double>() * v, hi = lo + Vec3d::Constant(v);
        best = std::min(best, (lo - p).cwiseMax(p - hi).cwiseMax(Vec3d::Zero()).norm());
      }
    }
  }
  return best;
}

TEST(ScriptedTour, VisitsEveryRoomWithinTheLimitsAndClearOfObstacles) {
  for (HousePreset preset : {HousePreset::kApartment, HousePreset::kHouse}) {
    HouseGeneratorConfig g;
    g.preset = preset;
    const Scene scene = generateHouse(g, 2);
    const GroundTruth gt = computeGroundTruth(scene, GroundTruthConfig{});
    ScriptedTourConfig cfg;
    cfg.extra_turn_heights_m = {0.6, 2.1};  // the vertical moves keep the clearance too
    const ScriptedTour tour(scene, gt, cfg);
    EXPECT_EQ(tour.visitedRooms().size() + tour.skippedRooms().size(), scene.rooms.size());
    EXPECT_GE(tour.visitedRooms().size(), scene.rooms.size() - 1) << housePresetName(preset);
    double max_speed = 0, max_yaw_rate = 0, min_clearance = 1e9;
    for (double t = 0; t <= tour.duration(); t += 0.05) {
      const TrajectoryPoint p = tour.at(t);
      max_speed = std::max(max_speed, p.velocity_W.norm());
      max_yaw_rate = std::max(max_yaw_rate, std::abs(p.yaw_rate_rad_s));
      min_clearance = std::min(min_clearance, clearanceToOccupied(gt, p.position_W, 5));
    }
    EXPECT_LE(max_speed, cfg.speed_m_s + 1e-6);
    EXPECT_LE(max_yaw_rate, cfg.yaw_rate_rad_s + 1e-6);
    // The rise from the start pose is the only move that is not checked (the start has 0.5 m
    // clearance by construction).
    EXPECT_GE(min_clearance, cfg.clearance_m - 1e-9);
    // Continuous: segment ends meet the next segment's start.
    const auto& segs = tour.segments();
    for (size_t k = 1; k < segs.size(); ++k) {
      EXPECT_LT((segs[k].motion.start() - segs[k - 1].motion.end()).norm(), 1e-9);
      EXPECT_NEAR(segs[k].t0, segs[k - 1].t0 + segs[k - 1].motion.duration(), 1e-9);
    }
  }
}

TEST(ScriptedTour, ExtraTurnHeightsAddAFullTurnAtEachHeightThatCanBeReachedInAVisitedRoom) {
  HouseGeneratorConfig g;
  g.preset = HousePreset::kApartment;
  const Scene scene = generateHouse(g, 1);
  const GroundTruth gt = computeGroundTruth(scene, GroundTruthConfig{});
  ScriptedTourConfig one;
  ScriptedTourConfig three = one;
  three.extra_turn_heights_m = {0.6, 2.1};
  const ScriptedTour a(scene, gt, one), b(scene, gt, three);
  ASSERT_EQ(a.visitedRooms(), b.visitedRooms());
  // Yaw swept while holding still at each height, by brute force over the segments.
  auto turned = [](const ScriptedTour& t, double z) {
    double yaw = 0;
    for (const TourSegment& s : t.segments()) {
      const Vec3d p0 = s.motion.start(), p1 = s.motion.end();
      if ((p1 - p0).norm() > 1e-9 || std::abs(p0.z() - z) > 1e-9) continue;
      yaw += std::abs(std::remainder(
          s.motion.at(s.motion.duration()).yaw_rad - s.motion.at(0).yaw_rad, 2 * M_PI));
    }
    return yaw;
  };
  // Brute force: the rooms whose centre column from the tour height to z keeps the clearance
  // from every occupied cube.
  auto reachable = [&](double z) {
    int n = 0;
    for (const Room& room : scene.rooms) {
      if (std::find(a.visitedRooms().begin(), a.visitedRooms().end(), room.name) ==
          a.visitedRooms().end()) {
        continue;
      }
      const Vec3d c = room.interior.center();
      bool clear = true;
      for (double h = std::min(z, one.height_m); h <= std::max(z, one.height_m); h += 0.01) {
        clear = clear && clearanceToOccupied(gt, Vec3d(c.x(), c.y(), h), 6) >= one.clearance_m;
      }
      n += clear;
    }
    return n;
  };
  EXPECT_NEAR(turned(a, 0.6), 0.0, 1e-9);
  for (double z : {0.6, 2.1}) {
    EXPECT_GE(reachable(z), 1) << z;
    EXPECT_NEAR(turned(b, z), reachable(z) * 2 * M_PI, 1e-6) << z;
  }
  EXPECT_GT(b.duration(), a.duration());
  // Every tour ends each room's extra turns back at the tour height before it moves on.
  for (const TourSegment& s : b.segments()) {
    const Vec3d p0 = s.motion.start(), p1 = s.motion.end();
    if (Vec2d(p1.x() - p0.x(), p1.y() - p0.y()).norm() > 1e-6 && p0.z() > 0.9) {
      EXPECT_NEAR(p0.z(), one.height_m, 1e-9);
    }
  }
  ScriptedTourConfig bad = one;
  bad.extra_turn_heights_m = {1.0, 9.0};
  try {
    ScriptedTour(scene, gt, bad);
    ADD_FAILURE() << "a height of 9 m was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("tour.extra_turn_heights_m[1]"), std::string::npos)
        << e.what();
  }
}

TEST(Plot, WritesAPngThroughGnuplot) {
  test::TempDir dir;
  PlotPanel p{"title with 'quotes'", "t [s]", "value", {}, 0, 1, {}};
  p.series.push_back({"a", {0, 1, 2}, {0.1, 0.5, std::nan("")}, {}, {}, false});
  // A line with a confidence band.
  p.series.push_back({"b", {0, 1, 2}, {0.2, 0.3, 0.9}, {0.1, 0.2, 0.8}, {0.3, 0.4, 1.0}, false});
  // Bars over named categories.
  PlotPanel bars{"bars", "", "count", {}, 0, 5, {"one", "two's"}};
  bars.series.push_back({"n", {0, 1}, {3, 4}, {}, {}, true});
  const auto png = dir.path() / "plot.png";
  writePlotPng(png, {p, bars}, 2, 400, 200);
  PlotPanel broken = p;
  broken.series[1].y_low.pop_back();
  EXPECT_THROW(writePlotPng(dir.path() / "broken.png", {broken}, 1, 400, 200),
               std::invalid_argument);
  std::ifstream f(png, std::ios::binary);
  char magic[8] = {};
  f.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename(), "plot.png") << "no temporary files left";
  }
}

// A 3-voxel map: two occupied voxels with classes, one free.
class ToyMap : public VoxelStateQuery {
 public:
  VoxelState state(const Vec3i& v) const override {
    if (v == Vec3i(2, 2, 0) || v == Vec3i(7, 7, 10)) return VoxelState::kOccupied;
    return v == Vec3i(5, 5, 0) ? VoxelState::kFree : VoxelState::kUnknown;
  }
  uint8_t label(const Vec3i& v) const override {
    return v == Vec3i(2, 2, 0) ? uint8_t(SemanticClass::kSofa) : uint8_t(SemanticClass::kChair);
  }
  bool hasLabels() const override { return true; }
};

TEST(MapSnapshot, OccupiedVoxelsAppearInTheirClassColourBelowTheCut) {
  OffscreenRenderer renderer;
  VoxelBox box;
  box.dims = Vec3i(10, 10, 12);
  Aabb region;
  region.min = Vec3d(0, 0, 0);
  region.max = Vec3d(0.8, 0.8, 1.0);
  const RenderedImage img =
      renderVoxelMapTopDown(renderer, ToyMap{}, box, 0.08, region, 100, 0.5, VoxelColoring::kClass);
  const RenderView view = RenderView::topDown(region, 100);
  const Vec3d centre_sofa(0.2, 0.2, 0.08), centre_chair(0.6, 0.6, 0.88);
  auto pixelAt = [&](const Vec3d& p_W) {
    const Vec3d p_C = view.T_W_C.inverse() * p_W;
    return img.color.at(int(p_C.x() / view.ortho_m_per_px + view.intrinsics.cx),
                        int(p_C.y() / view.ortho_m_per_px + view.intrinsics.cy));
  };
  const Rgb sofa = semanticClassColor(SemanticClass::kSofa);
  const Rgb got = pixelAt(centre_sofa);
  // Flat shading from above keeps a top face close to its colour.
  EXPECT_NEAR(got.r, sofa.r, 40);
  EXPECT_NEAR(got.g, sofa.g, 40);
  EXPECT_NEAR(got.b, sofa.b, 40);
  const Rgb bg = pixelAt(centre_chair);  // above the 0.5 m cut: not drawn
  EXPECT_EQ(bg, (Rgb{255, 255, 255}));
}

}  // namespace
}  // namespace foresight

namespace foresight {
namespace {

TEST(MapSnapshot, ExplorableTintCoversTheExplorableFloorColumns) {
  HouseGeneratorConfig g;
  g.preset = HousePreset::kApartment;
  const Scene scene = generateHouse(g, 1);
  const GroundTruth gt = computeGroundTruth(scene, GroundTruthConfig{});
  const RenderView view = RenderView::topDown(scene.bounds, 300);
  ColorImage img(view.intrinsics.width, view.intrinsics.height, Rgb{0, 0, 0});
  tintExplorableTopDown(view, gt, {255, 255, 255}, 1.0, &img);
  int64_t tinted = 0;
  for (const Rgb& p : img.data) tinted += p.r == 255;
  // Brute force: floor columns with any explorable free voxel.
  int64_t columns = 0;
  const VoxelBox& b = gt.occupancy.box;
  for (int x = 0; x < b.dims.x(); ++x) {
    for (int y = 0; y < b.dims.y(); ++y) {
      bool any = false;
      for (int z = 0; z < b.dims.z() && !any; ++z) {
        any = gt.explorableAt(b.origin + Vec3i(x, y, z)) == Explorable::kFree;
      }
      columns += any;
    }
  }
  const double voxel = gt.occupancy.voxel_size_m, px = view.ortho_m_per_px;
  ASSERT_GT(columns, 100);
  EXPECT_NEAR(double(tinted) * px * px, double(columns) * voxel * voxel,
              0.05 * double(columns) * voxel * voxel);
  // The start is explorable; the bounds' corner (outside the walls) is not.
  const Vec3d start = scene.T_W_start.translation();
  const Vec3d c = view.T_W_C.inverse() * start;
  EXPECT_EQ(img.at(int(c.x() / px + view.intrinsics.cx), int(c.y() / px + view.intrinsics.cy)).r, 255);
  EXPECT_EQ(img.at(0, 0).r, 0);
}

}  // namespace
}  // namespace foresight
