// The Embree RGB-D camera against a brute-force ray caster kept here, and its noise model.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "foresight/common/random.h"
#include "analytic_scenes.h"
#include "foresight/scenes/primitives.h"
#include "foresight/sim/depth_noise.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight {
namespace {

// Möller–Trumbore in double precision; returns the ray parameter or +inf.
double intersect(const Vec3d& o, const Vec3d& d, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d e1 = b - a, e2 = c - a;
  const Vec3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-15) return std::numeric_limits<double>::infinity();
  const Vec3d s = o - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return std::numeric_limits<double>::infinity();
  const Vec3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return std::numeric_limits<double>::infinity();
  const double t = e2.dot(q) / det;
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

struct BruteHit {
  double t = std::numeric_limits<double>::infinity();
  double second_t = std::numeric_limits<double>::infinity();  // nearest hit of another object
  int object = -1;
};

BruteHit bruteForce(const Scene& scene, const Vec3d& o, const Vec3d& d) {
  BruteHit h;
  std::vector<double> best(scene.objects.size(), std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const auto& m = scene.objects[k].mesh;
    for (const auto& t : m.triangles) {
      best[k] = std::min(best[k], intersect(o, d, m.vertices[t[0]].cast<double>(),
                                            m.vertices[t[1]].cast<double>(),
                                            m.vertices[t[2]].cast<double>()));
    }
  }
  for (size_t k = 0; k < best.size(); ++k) {
    if (best[k] < h.t) {
      h.second_t = h.t;
      h.t = best[k];
      h.object = int(k);
    } else if (best[k] < h.second_t) {
      h.second_t = best[k];
    }
  }
  return h;
}

Scene randomScene(uint64_t seed) {
  Rng rng(seed);
  Scene s;
  s.name = "random";
  for (int i = 0; i < 24; ++i) {
    SceneObject o;
    o.name = "o" + std::to_string(i);
    o.semantic_class = SemanticClass(1 + i % 11);
    o.color = {uint8_t(rng.uniformInt(0, 255)), uint8_t(rng.uniformInt(0, 255)),
               uint8_t(rng.uniformInt(0, 255))};
    const Vec3d c(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-1.5, 1.5));
    switch (i % 3) {
      case 0:
        o.mesh = makeOrientedBox(c, Vec3d(rng.uniform(0.1, 0.8), rng.uniform(0.1, 0.8),
                                          rng.uniform(0.1, 0.8)),
                                 rng.uniform(0, M_PI));
        break;
      case 1: o.mesh = makeCylinder(c, rng.uniform(0.1, 0.5), rng.uniform(0.2, 1.5), 24); break;
      default: o.mesh = makeSphere(c, rng.uniform(0.2, 0.7), 12, 18); break;
    }
    s.objects.push_back(std::move(o));
  }
  s.bounds.min = Vec3d::Constant(-6);
  s.bounds.max = Vec3d::Constant(6);
  return s;
}

RgbdCameraConfig smallCamera(bool noise) {
  RgbdCameraConfig c;
  c.intrinsics = CameraIntrinsics::fromHorizontalFov(160, 120, M_PI / 2);
  c.noise.enabled = noise;
  c.max_depth_m = 20.0;
  return c;
}

Transform lookFrom(const Vec3d& p, double yaw, double pitch) {
  Transform T_W_B = Transform::Identity();
  T_W_B.translation() = p;
  T_W_B.linear() = (Eigen::AngleAxisd(yaw, Vec3d::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3d::UnitY()))
                       .toRotationMatrix();
  return T_W_B * defaultCameraMount();
}

TEST(RgbdCamera, MatchesBruteForceRayCasterOnRandomScenes) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene scene = randomScene(seed);
    const RgbdCamera camera(scene, smallCamera(false));
    Rng rng(100 + seed);
    for (int view = 0; view < 2; ++view) {
      const Transform T_W_C = lookFrom(Vec3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 0),
                                       rng.uniform(-M_PI, M_PI), rng.uniform(-0.4, 0.4));
      const RgbdFrame f = camera.render(T_W_C, 0, 0);
      const auto& K = camera.config().intrinsics;
      int hits = 0, ties = 0;
      for (int v = 0; v < K.height; ++v) {
        for (int u = 0; u < K.width; ++u) {
          const Vec3d d = T_W_C.linear() * K.pixelRay(u, v);
          const BruteHit h = bruteForce(scene, T_W_C.translation(), d);
          const double ref = h.t < camera.config().max_depth_m ? h.t : 0.0;
          ASSERT_NEAR(f.depth.at(u, v), ref, 1e-4) << "pixel " << u << "," << v;
          if (ref == 0.0) {
            ASSERT_EQ(f.object_ids.at(u, v), -1);
            ASSERT_EQ(f.labels.at(u, v), kUnknownLabel);
            continue;
          }
          ++hits;
          // Where two objects interpenetrate their depths coincide; ids are then ambiguous.
          if (h.second_t - h.t < 1e-4) {
            ++ties;
            continue;
          }
          ASSERT_EQ(f.object_ids.at(u, v), h.object) << "pixel " << u << "," << v;
          ASSERT_EQ(f.labels.at(u, v), uint8_t(scene.objects[size_t(h.object)].semantic_class));
        }
      }
      EXPECT_GT(hits, K.width * K.height / 20) << "the view must see something";
      EXPECT_LT(ties, 5);
    }
  }
}

Scene wallScene(double distance) {
  return test::sceneOf("wall",
                       {test::boxObject("wall", SemanticClass::kWall, Vec3d(distance, -20, -20),
                                        Vec3d(distance + 0.2, 20, 20))},
                       Vec3d::Constant(-30), Vec3d::Constant(30));
}

TEST(RgbdCamera, ReportsPlanarDepthAndClassesOfAWall) {
  const Scene scene = wallScene(2.0);
  RgbdCameraConfig cfg = smallCamera(false);
  const RgbdCamera camera(scene, cfg);
  const RgbdFrame f = camera.render(defaultCameraMount(), 0, 0);  // body at the origin, facing +x
  for (int v = 0; v < f.depth.height; ++v) {
    for (int u = 0; u < f.depth.width; ++u) {
      ASSERT_NEAR(f.depth.at(u, v), 1.7, 1e-5) << "planar, not Euclidean, depth";
      ASSERT_EQ(f.labels.at(u, v), uint8_t(SemanticClass::kWall));
      ASSERT_EQ(f.object_ids.at(u, v), 0);
    }
  }
  // Facing away: nothing within range, every pixel invalid.
  Transform back = Transform::Identity();
  back.linear() = Eigen::AngleAxisd(M_PI, Vec3d::UnitZ()).toRotationMatrix();
  const RgbdFrame g = camera.render(back * defaultCameraMount(), 0, 0);
  for (size_t i = 0; i < g.depth.size(); ++i) {
    ASSERT_EQ(g.depth.data[i], 0.0f);
    ASSERT_EQ(g.object_ids.data[i], -1);
  }
}

TEST(RgbdCamera, NoiseIsDeterministicIndependentOfThreadsAndHasTheModelsSigma) {
  const Scene scene = wallScene(3.3);  // planar depth 3.0 from a camera 0.3 m ahead of the body
  RgbdCameraConfig cfg = smallCamera(true);
  cfg.num_threads = 1;
  const RgbdCamera one(scene, cfg);
  cfg.num_threads = 2;
  const RgbdCamera two(scene, cfg);
  const Transform T_W_C = defaultCameraMount();
  const RgbdFrame a = one.render(T_W_C, 7, 3), b = two.render(T_W_C, 7, 3);
  ASSERT_EQ(a.depth.data, b.depth.data) << "thread count changed the frame";
  const RgbdFrame c = two.render(T_W_C, 7, 4);
  EXPECT_NE(a.depth.data, c.depth.data) << "frames must draw fresh noise";
  double sum = 0, sum2 = 0;
  int n = 0;
  for (float d : a.depth.data) {
    if (d <= 0) continue;
    sum += d - 3.0;
    sum2 += (d - 3.0) * (d - 3.0);
    ++n;
  }
  ASSERT_EQ(n, int(a.depth.size())) << "a frontal wall has no grazing dropout";
  const double sigma = axialSigma(cfg.noise, 3.0);
  EXPECT_NEAR(sum / n, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.03 * sigma);
}

TEST(DepthNoise, HashedNormalsHaveTheGaussiansMomentsAndTails) {
  constexpr int kN = 1 << 20;
  double m1 = 0, m2 = 0, m4 = 0;
  int beyond1 = 0, beyond2 = 0, beyond3 = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = standardNormalFromHash(hash64(5, uint64_t(i)));
    m1 += x;
    m2 += x * x;
    m4 += x * x * x * x;
    beyond1 += std::abs(x) > 1;
    beyond2 += std::abs(x) > 2;
    beyond3 += std::abs(x) > 3;
  }
  m1 /= kN;
  m2 /= kN;
  m4 /= kN;
  EXPECT_NEAR(m1, 0.0, 4.0 / std::sqrt(double(kN)));
  EXPECT_NEAR(m2, 1.0, 0.006);  // sd of the sample variance: sqrt(2 / N) = 0.0014
  EXPECT_NEAR(m4, 3.0, 0.05);   // kurtosis of a Gaussian
  // Two-sided tail probabilities of N(0, 1).
  EXPECT_NEAR(double(beyond1) / kN, 0.317311, 0.002);
  EXPECT_NEAR(double(beyond2) / kN, 0.0455003, 0.0008);
  EXPECT_NEAR(double(beyond3) / kN, 0.0026998, 0.0002);
}

TEST(DepthNoise, ThePacketCallEqualsThePerPixelCall) {
  // Depths including invalid ones, incidences across the dropout band, scattered pixel indices.
  Rng rng(12);
  constexpr int kN = 4096;
  std::vector<float> depth(kN), cosine(kN);
  std::vector<uint64_t> pixel(kN);
  for (int i = 0; i < kN; ++i) {
    depth[size_t(i)] = i % 17 == 0 ? 0.0f : float(rng.uniform(0.05, 6.0));
    cosine[size_t(i)] = float(rng.uniform(0.0, 1.0));
    pixel[size_t(i)] = uint64_t(rng.uniformInt(0, 640 * 480 - 1));
  }
  for (bool enabled : {true, false}) {
    DepthNoiseConfig c;
    c.enabled = enabled;
    const DepthNoiseModel model(c);
    const Hash64Prefix frame(3, 41);
    std::vector<float> batch = depth;
    model.apply(kN, batch.data(), cosine.data(), pixel.data(), frame);
    int dropped = 0;
    for (int i = 0; i < kN; ++i) {
      const float one = model.apply(depth[size_t(i)], double(cosine[size_t(i)]), frame, pixel[size_t(i)]);
      ASSERT_EQ(batch[size_t(i)], one) << "pixel " << i;  // bit-identical
      dropped += depth[size_t(i)] > 0 && one == 0.0f;
    }
    if (enabled) {
      EXPECT_GT(dropped, 100) << "the dropout band was exercised";
    } else {
      EXPECT_EQ(batch, depth);
    }
  }
}

TEST(RgbdCamera, DropsPixelsAtGrazingIncidence) {
  // A floor seen from 1 m: incidence grows towards the horizon.
  const Scene s = test::sceneOf(
      "floor", {test::boxObject("floor", SemanticClass::kFloor, Vec3d(-50, -50, -0.1), Vec3d(50, 50, 0))},
      Vec3d::Constant(-60), Vec3d::Constant(60));
  RgbdCameraConfig cfg = smallCamera(true);
  cfg.max_depth_m = 80.0;
  const RgbdCamera camera(s, cfg);
  Transform T_W_B = Transform::Identity();
  T_W_B.translation() = Vec3d(0, 0, 1.0);
  const Transform T_W_C = T_W_B * defaultCameraMount();
  const RgbdFrame f = camera.render(T_W_C, 1, 0);
  const auto& K = cfg.intrinsics;
  int steep_dropped = 0, grazing_kept = 0, steep = 0, grazing = 0;
  for (int v = K.height / 2 + 1; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Vec3d d = (T_W_C.linear() * K.pixelRay(u, v)).normalized();
      const double incidence = std::acos(std::abs(d.z())) * 180 / M_PI;
      if (incidence < cfg.noise.dropout_start_deg) {
        ++steep;
        steep_dropped += f.depth.at(u, v) == 0.0f;
      } else if (incidence > cfg.noise.dropout_full_deg) {
        ++grazing;
        grazing_kept += f.depth.at(u, v) > 0.0f;
      }
    }
  }
  ASSERT_GT(steep, 100);
  ASSERT_GT(grazing, 100);
  EXPECT_EQ(steep_dropped, 0);
  EXPECT_EQ(grazing_kept, 0);
}

TEST(RgbdCamera, SingleRaysAgreeWithPackets) {
  const Scene scene = randomScene(9);
  const RgbdCamera camera(scene, smallCamera(false));
  const Transform T_W_C = lookFrom(Vec3d(0.2, -0.3, 0.1), 0.7, 0.1);
  const RgbdFrame p = camera.render(T_W_C, 0, 0, TraceMode::kPacket16);
  const RgbdFrame s1 = camera.render(T_W_C, 0, 0, TraceMode::kSingle);
  int differ = 0;
  for (size_t i = 0; i < p.depth.size(); ++i) {
    ASSERT_NEAR(p.depth.data[i], s1.depth.data[i], 1e-5);
    differ += p.object_ids.data[i] != s1.object_ids.data[i];
  }
  EXPECT_EQ(differ, 0);
}

TEST(RgbdCamera, PacketWidthsAgree) {
  // The 4x4 tile traced as one 16-ray packet, two 8s or four 4s, and the CPU's native width:
  // the same hits (Embree's packet kernels may differ in the last bits of t between widths),
  // the same noise (a pure function of seed, frame and pixel) on top.
  const Scene scene = randomScene(9);
  const RgbdCamera camera(scene, smallCamera(true));
  const Transform T_W_C = lookFrom(Vec3d(0.2, -0.3, 0.1), 0.7, 0.1);
  const RgbdFrame p16 = camera.render(T_W_C, 4, 2, TraceMode::kPacket16);
  for (const TraceMode m : {TraceMode::kPacket8, TraceMode::kPacket4, TraceMode::kAuto}) {
    const RgbdFrame p = camera.render(T_W_C, 4, 2, m);
    int hits = 0;
    for (size_t i = 0; i < p.depth.size(); ++i) {
      ASSERT_NEAR(p.depth.data[i], p16.depth.data[i], 1e-5) << "pixel " << i;
      ASSERT_EQ(p.object_ids.data[i], p16.object_ids.data[i]) << "pixel " << i;
      hits += p.depth.data[i] > 0;
    }
    EXPECT_GT(hits, int(p.depth.size() / 4));
  }
}

TEST(RgbdCamera, DepthAndColourOnlyGiveTheSameDepthAndColourAndNoLabels) {
  const Scene scene = randomScene(5);
  const RgbdCamera camera(scene, smallCamera(true));
  const Transform T_W_C = lookFrom(Vec3d(0.1, 0.2, 0.0), 1.1, 0.2);
  const RgbdFrame all = camera.render(T_W_C, 6, 3);
  RgbdFrame part;
  camera.renderInto(T_W_C, 6, 2, &part);  // a full frame first: its labels must not survive
  camera.renderInto(T_W_C, 6, 3, &part, TraceMode::kAuto, RgbdChannels::kDepthColor);
  EXPECT_EQ(part.depth.data, all.depth.data);
  ASSERT_EQ(part.color.size(), all.color.size());
  for (size_t i = 0; i < all.color.size(); ++i) {
    ASSERT_EQ(part.color.data[i].r, all.color.data[i].r);
    ASSERT_EQ(part.color.data[i].g, all.color.data[i].g);
    ASSERT_EQ(part.color.data[i].b, all.color.data[i].b);
  }
  EXPECT_EQ(part.labels.size(), 0u);
  EXPECT_EQ(part.object_ids.size(), 0u);
}

TEST(RgbdCamera, RenderIntoAReusedFrameEqualsAFreshRender) {
  const Scene scene = randomScene(5);
  const RgbdCamera camera(scene, smallCamera(true));
  const Transform a = lookFrom(Vec3d(0, 0, 0), 0.3, 0.0), b = lookFrom(Vec3d(0.5, 0.2, 0.1), 2.5, 0.3);
  RgbdFrame reused;
  camera.renderInto(a, 3, 1, &reused);
  camera.renderInto(b, 3, 2, &reused);  // pixels valid in a but not in b must be reset
  const RgbdFrame fresh = camera.render(b, 3, 2);
  EXPECT_EQ(reused.depth.data, fresh.depth.data);
  EXPECT_EQ(reused.labels.data, fresh.labels.data);
  EXPECT_EQ(reused.object_ids.data, fresh.object_ids.data);
  for (size_t i = 0; i < fresh.color.size(); ++i) ASSERT_TRUE(reused.color.data[i] == fresh.color.data[i]);
  EXPECT_TRUE(reused.T_W_C.isApprox(b));
  int valid_a = 0;
  for (float d : camera.render(a, 3, 1).depth.data) valid_a += d > 0;
  int valid_b = 0;
  for (float d : fresh.depth.data) valid_b += d > 0;
  EXPECT_NE(valid_a, valid_b) << "the two views must differ for the test to mean anything";
}

TEST(RgbdCameraConfig, RejectsBadValuesByName) {
  RgbdCameraConfig c;
  c.num_threads = 0;
  try {
    c.validate("camera");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("camera.num_threads"), std::string::npos);
  }
  c = RgbdCameraConfig{};
  c.noise.dropout_full_deg = 60;  // below dropout_start_deg
  EXPECT_THROW(c.validate("camera"), std::invalid_argument);
}

}  // namespace
}  // namespace foresight
