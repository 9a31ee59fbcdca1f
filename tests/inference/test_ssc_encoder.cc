// SSC volume placement, distance transform and encoder against analytic scenes and brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "analytic_scenes.h"
#include "inference/ssc_test_frames.h"
#include "foresight/common/random.h"
#include "foresight/common/voxel_grid.h"
#include "foresight/inference/distance_transform.h"
#include "foresight/inference/ssc_encoder.h"
#include "foresight/sim/rgbd_camera.h"
#include "test_paths.h"

namespace foresight {
namespace {

using test::cameraPose;
using test::kV;
using test::WallFrame;

TEST(SscVolume, PlacementTurnsToTheNearestRightAngleAndSitsOnTheFloor) {
  SscPlacementConfig cfg;
  cfg.forward_offset_m = 0.4;
  struct Case {
    double heading;
    int axis_a, sign_a, axis_c, sign_c;
  } cases[] = {{0.1, 0, 1, 1, -1},          {M_PI / 2 - 0.3, 1, 1, 0, 1},
               {M_PI + 0.7, 0, -1, 1, 1},   {-M_PI / 2 + 0.2, 1, -1, 0, -1},
               {M_PI / 4 - 0.01, 0, 1, 1, -1}};
  for (const Case& c : cases) {
    const Transform T = cameraPose(Vec3d(1.03, -2.51, 1.2), c.heading, 0.3);
    const SscVolume vol = placeSscVolume(T, cfg, kV);
    EXPECT_EQ(vol.worldAxis(0), c.axis_a) << c.heading;
    EXPECT_EQ(vol.sign(0), c.sign_a) << c.heading;
    EXPECT_EQ(vol.worldAxis(2), c.axis_c) << c.heading;
    EXPECT_EQ(vol.sign(2), c.sign_c) << c.heading;
    // c = a × up: the camera's right.
    EXPECT_TRUE(vol.axisDirection_W(0).cross(Vec3d::UnitZ()).isApprox(vol.axisDirection_W(2)));
    EXPECT_TRUE(vol.alignedTo(kV));
    EXPECT_NEAR(vol.origin_W().z(), -kV, 1e-12);
    // Near face 0.4 m ahead (to the grid), camera laterally centred (to the grid).
    const Vec3d q = vol.toVolume(T.translation());
    EXPECT_NEAR(q.x(), -0.4, kV / 2 + 1e-9);
    EXPECT_NEAR(q.z(), 2.4, kV / 2 + 1e-9);
  }
}

TEST(SscVolume, OutputVoxelsAreMapVoxelsForAnyPose) {
  Rng rng(7);
  SscPlacementConfig cfg;
  for (int trial = 0; trial < 200; ++trial) {
    cfg.forward_offset_m = rng.uniform(-1.0, 1.0);
    cfg.lateral_offset_m = rng.uniform(-0.5, 0.5);
    const Vec3d p(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(0.3, 2.5));
    const Transform T =
        cameraPose(p, rng.uniform(-M_PI, M_PI), rng.uniform(-0.6, 0.6), rng.uniform(-0.2, 0.2));
    const SscVolume vol = placeSscVolume(T, cfg, kV);
    ASSERT_TRUE(vol.alignedTo(kV));
    for (int s = 0; s < 50; ++s) {
      const Vec3i k(int(rng.uniform(0, 60)), int(rng.uniform(0, 36)), int(rng.uniform(0, 60)));
      const Vec3i m = vol.mapVoxelOf(k);
      // The map voxel holds the coarse centre, and the coarse voxel's 8 corners are its corners.
      ASSERT_EQ(voxelIndexOf(vol.coarseCenter_W(k), kV), m);
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3d q((k.x() + (corner & 1)) * kV, (k.y() + ((corner >> 1) & 1)) * kV,
                      (k.z() + ((corner >> 2) & 1)) * kV);
        const Vec3d w = vol.toWorld(q);
        const Vec3d lo = m.cast<double>() * kV, hi = lo + Vec3d::Constant(kV);
        for (int n = 0; n < 3; ++n) {
          ASSERT_TRUE(std::abs(w[n] - lo[n]) < 1e-9 || std::abs(w[n] - hi[n]) < 1e-9);
        }
      }
      // Fine voxels of the block map to the same coarse voxel.
      Vec3i f;
      ASSERT_TRUE(vol.fineVoxelOf(vol.coarseCenter_W(k), &f));
      ASSERT_EQ(f / 4, k);
    }
  }
}

TEST(SscVolume, RejectsAVolumeWhoseHeightAxisIsNotUp) {
  EXPECT_THROW(SscVolume(Vec3d::Zero(), {0, 1, 2}, {1, 1, 1}, 0.02), std::invalid_argument);
  EXPECT_THROW(SscVolume(Vec3d::Zero(), {0, 2, 0}, {1, 1, 1}, 0.02), std::invalid_argument);
  EXPECT_THROW(SscVolume(Vec3d::Zero(), {0, 2, 1}, {1, -1, 1}, 0.02), std::invalid_argument);
}

TEST(DistanceTransform, MatchesBruteForceWithTruncation) {
  const std::array<int, 3> dims = {13, 9, 17};
  std::mt19937 gen(3);
  std::vector<uint8_t> seed(size_t(dims[0] * dims[1] * dims[2]), 0);
  for (auto& s : seed) s = (gen() % 97) == 0;
  seed[5] = 1;
  for (float trunc : {4.0f, 16.0f, 1e9f}) {
    for (int threads : {1, 3}) {
      const std::vector<float> d = squaredDistanceTransform(seed, dims, trunc, threads);
      for (int x = 0; x < dims[0]; ++x) {
        for (int y = 0; y < dims[1]; ++y) {
          for (int z = 0; z < dims[2]; ++z) {
            double best = std::numeric_limits<double>::infinity();
            for (int i = 0; i < int(seed.size()); ++i) {
              if (!seed[size_t(i)]) continue;
              const int sx = i / (dims[1] * dims[2]), sy = (i / dims[2]) % dims[1],
                        sz = i % dims[2];
              best = std::min(best, double((x - sx) * (x - sx) + (y - sy) * (y - sy) +
                                           (z - sz) * (z - sz)));
            }
            const float got = d[size_t((x * dims[1] + y) * dims[2] + z)];
            if (best < trunc) {
              ASSERT_EQ(got, float(best)) << x << ' ' << y << ' ' << z << " trunc " << trunc;
            } else {
              ASSERT_EQ(got, kFarSquaredDistance) << x << ' ' << y << ' ' << z;
            }
          }
        }
      }
    }
  }
}

// A camera 1.2 m up looking along +x at a wall 3 m ahead: constant planar depth 3 m.
TEST(SscEncoder, WallGivesSurfaceSignsAndDistances) {
  WallFrame w;
  SscEncoderConfig cfg;
  const SscInput in = encodeSscFrame(w.depth, w.K, w.T, w.volume, cfg);
  // Volume: a = +x from x = 0 (the camera at 0.01 rounds to 0), c = −y from y = 2.4, bottom
  // at z = −0.08. The wall at x = 3.01 lies in fine slice a = 150.
  ASSERT_EQ(w.volume.worldAxis(0), 0);
  ASSERT_NEAR(w.volume.origin_W().x(), 0.0, 1e-12);
  ASSERT_NEAR(w.volume.origin_W().y(), 2.4, 1e-12);
  const int a_wall = 150;
  int in_view = 0, unseen = 0;
  for (int a = 0; a < 240; ++a) {
    for (int b = 0; b < 144; b += 7) {
      for (int c = 0; c < 240; c += 5) {
        const float f = in.tsdf[size_t(SscVolume::fineTensorIndex(a, b, c))];
        // Voxel centre in the world and in the camera (forward x − 0.01, right −y, down −z).
        const double x = (a + 0.5) * 0.02, y = 2.4 - (c + 0.5) * 0.02, z = -0.08 + (b + 0.5) * 0.02;
        const double depth = x - 0.01, right = -y, down = 1.2 - z;
        const double tol = 1e-3;
        const bool inside = depth > 0 && std::abs(right) < depth * (1 - tol) &&
                            std::abs(down) < 0.75 * depth * (1 - tol);
        const bool outside = depth <= 0 || std::abs(right) > depth * (1 + tol) ||
                             std::abs(down) > 0.75 * depth * (1 + tol);
        if (a == a_wall && inside) {
          EXPECT_EQ(f, kSscSurface) << a << ' ' << b << ' ' << c;
        } else if (inside) {
          const double r = std::abs(a - a_wall) / 12.0;
          const float mag = float(std::max(0.001, 1.0 - std::min(1.0, r)));
          EXPECT_EQ(f, a < a_wall ? mag : -mag) << a << ' ' << b << ' ' << c;
          ++in_view;
        } else if (outside && a != a_wall) {
          EXPECT_EQ(f, kSscUnseen) << a << ' ' << b << ' ' << c;
          ++unseen;
        }
      }
    }
  }
  EXPECT_GT(in_view, 50000);
  EXPECT_GT(unseen, 10000);
}

TEST(SscEncoder, PixelIndexIsTheVoxelOfTheBackProjectedPoint) {
  WallFrame w;
  const SscInput in = encodeSscFrame(w.depth, w.K, w.T, w.volume, SscEncoderConfig{});
  int inside = 0;
  for (int v = 0; v < 480; v += 13) {
    for (int u = 0; u < 640; u += 11) {
      // Independent: camera right = −y, image down = −z, forward = +x.
      const double xr = (u + 0.5 - w.K.cx) / w.K.fx * 3.0, yd = (v + 0.5 - w.K.cy) / w.K.fy * 3.0;
      const Vec3d p(0.01 + 3.0, -xr, 1.2 - yd);
      const int a = int(std::floor(p.x() / 0.02));
      const int b = int(std::floor((p.z() + 0.08) / 0.02));
      const int c = int(std::floor((w.volume.origin_W().y() - p.y()) / 0.02));
      const int64_t got = in.position[size_t(v * 640 + u)];
      if (a >= 0 && a < 240 && b >= 0 && b < 144 && c >= 0 && c < 240) {
        EXPECT_EQ(got, (int64_t(c) * 144 + b) * 240 + a) << u << ' ' << v;
        EXPECT_EQ(in.tsdf[size_t(SscVolume::fineTensorIndex(a, b, c))], kSscSurface);
        ++inside;
      } else {
        EXPECT_EQ(got, 0) << u << ' ' << v;
      }
    }
  }
  EXPECT_GT(inside, 500);
}

TEST(SscEncoder, InvalidPixelsEncodeAsUnseenWithIndexZero) {
  WallFrame w;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 320; ++u) {
      w.depth.at(u, v) = (u + v) % 2 ? 0.0f : std::numeric_limits<float>::quiet_NaN();
    }
  }
  const SscInput in = encodeSscFrame(w.depth, w.K, w.T, w.volume, SscEncoderConfig{});
  for (int v = 0; v < 480; v += 7) {
    EXPECT_EQ(in.position[size_t(v * 640 + 100)], 0);
    EXPECT_EQ(in.depth[size_t(v * 640 + 101)], 0.0f);
    EXPECT_EQ(in.depth[size_t(v * 640 + 100)], 0.0f);
  }
  for (float f : in.tsdf) ASSERT_TRUE(std::isfinite(f));
  // Left half of the image (camera left = +y = small c) sees nothing: unseen behind the wall.
  EXPECT_EQ(in.tsdf[size_t(SscVolume::fineTensorIndex(160, 60, 60))], kSscUnseen);
  EXPECT_LT(in.tsdf[size_t(SscVolume::fineTensorIndex(160, 60, 180))], 0.0f);
}

TEST(SscEncoder, BoxOnTheFloorIsOccludedBehindItsFaceAndTheFloorIsInTheLowestSlices) {
  const Scene scene = test::sceneOf(
      "box", {test::boxObject("floor", SemanticClass::kFloor, {-1, -5, -0.2}, {9, 5, 0}),
              test::boxObject("box", SemanticClass::kFurniture, {2.0, -0.5, 0}, {2.8, 0.5, 0.8})},
      {-1, -5, -0.2}, {9, 5, 3});
  RgbdCameraConfig cam;
  cam.noise.enabled = false;
  const RgbdCamera camera(scene, cam);
  const Transform T = cameraPose(Vec3d(0.0, 0.0, 1.5), 0.0, 0.35);
  const RgbdFrame frame = camera.render(T, 1, 0);
  const SscVolume vol = placeSscVolume(T, SscPlacementConfig{}, kV);
  const SscInput in = encodeSscFrame(frame.depth, cam.intrinsics, T, vol, SscEncoderConfig{});
  auto at = [&](const Vec3d& p) {
    Vec3i f;
    EXPECT_TRUE(vol.fineVoxelOf(p, &f));
    return in.tsdf[size_t(SscVolume::fineTensorIndex(f[0], f[1], f[2]))];
  };
  EXPECT_LT(at({2.4, 0.0, 0.4}), 0.0f);    // inside the box: occluded
  EXPECT_LT(at({3.5, 0.0, 0.1}), 0.0f);    // in the box's shadow on the floor side
  EXPECT_GT(at({1.5, 0.0, 0.4}), 0.0f);    // in front of the box: observed free
  EXPECT_LT(at({1.5, 0.0, -0.05}), 0.0f);  // under the floor: occluded
  // Every floor hit lands in fine height slices 3–4 (z = 0 with the bottom at −0.08 m), i.e.
  // coarse slices 0–1, and nothing else there but floor.
  int floor_hits = 0;
  for (size_t pix = 0; pix < in.position.size(); ++pix) {
    if (frame.labels.data[pix] != uint8_t(SemanticClass::kFloor) || in.position[pix] == 0) {
      continue;
    }
    const int b = int((in.position[pix] / 240) % 144);
    EXPECT_TRUE(b == 3 || b == 4) << b;
    ++floor_hits;
  }
  EXPECT_GT(floor_hits, 10000);
}

TEST(SscEncoder, EncodingDoesNotDependOnTheThreadCount) {
  // The fusion consumes the encoder's output through a single-threaded loop, so a thread-count
  // independent encoding makes the fused map independent of it too (the network's own thread
  // count is part of the config and the record).
  WallFrame w;
  for (int v = 100; v < 300; ++v) {
    for (int u = 200; u < 400; ++u) w.depth.at(u, v) = 1.5f + 0.001f * float(u + v);
  }
  SscEncoderConfig one, three;
  one.num_threads = 1;
  three.num_threads = 3;
  const SscInput a = encodeSscFrame(w.depth, w.K, w.T, w.volume, one);
  const SscInput b = encodeSscFrame(w.depth, w.K, w.T, w.volume, three);
  EXPECT_EQ(a.tsdf, b.tsdf);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.surface_voxels, b.surface_voxels);
}

TEST(SscEncoder, CoarseMasksFollowTheReferenceRule) {
  std::vector<float> tsdf(size_t(kSscFineCount), kSscUnseen);
  auto set = [&](int a, int b, int c, float f) {
    tsdf[size_t(SscVolume::fineTensorIndex(a, b, c))] = f;
  };
  // Block (0,0,0): 3 surface voxels → evaluated, not "occluded".
  set(0, 0, 0, 1.0f);
  set(1, 0, 0, 1.0f);
  set(2, 0, 0, 1.0f);
  // Block (1,0,0): one occluded voxel and 2 surface → both.
  set(4, 0, 0, -0.3f);
  set(5, 0, 0, 1.0f);
  set(6, 0, 0, 1.0f);
  // Block (2,0,0): observed free only → neither.
  set(8, 0, 0, 0.5f);
  const SscCoarseMasks m = coarseEvaluationMasks(tsdf);
  EXPECT_EQ(m.nonempty[size_t(SscVolume::coarseIndex(0, 0, 0))], 1);
  EXPECT_EQ(m.occluded[size_t(SscVolume::coarseIndex(0, 0, 0))], 0);
  EXPECT_EQ(m.nonempty[size_t(SscVolume::coarseIndex(1, 0, 0))], 1);
  EXPECT_EQ(m.occluded[size_t(SscVolume::coarseIndex(1, 0, 0))], 1);
  EXPECT_EQ(m.nonempty[size_t(SscVolume::coarseIndex(2, 0, 0))], 0);
  EXPECT_EQ(std::count(m.nonempty.begin(), m.nonempty.end(), 1), 2);
}

TEST(SscEncoder, ViewMaskIsTheFrustumWithinRange) {
  WallFrame w;
  const std::vector<uint8_t> mask = coarseViewMask(w.volume, w.K, w.T, 0.1, 5.0);
  const Transform T_C_W = w.T.inverse();
  int in_view = 0;
  for (int64_t l = 0; l < kSscCoarseCount; ++l) {
    const Vec3d p_C = T_C_W * w.volume.coarseCenter_W(SscVolume::coarseFromIndex(l));
    // 90° horizontal FOV: |x| < z; vertical: |y| < 0.75 z.
    const bool expect = p_C.z() >= 0.1 && p_C.z() <= 5.0 && std::abs(p_C.x()) < p_C.z() &&
                        std::abs(p_C.y()) < 0.75 * p_C.z();
    if (std::abs(std::abs(p_C.x()) - p_C.z()) < 1e-6) continue;  // on the boundary
    ASSERT_EQ(mask[size_t(l)], expect) << l;
    in_view += expect;
  }
  EXPECT_GT(in_view, 20000);
}

}  // namespace
}  // namespace foresight
