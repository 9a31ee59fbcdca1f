// The UNet2d input encoding against the analytic wall, and the dataset's shard and manifest
// files: exact round trips and clear errors for damaged or mismatched files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "foresight/common/atomic_file.h"
#include "foresight/common/random.h"
#include "foresight/common/semantic_class.h"
#include "foresight/inference/ssc_dataset.h"
#include "foresight/inference/ssc_grid_encoder.h"
#include "foresight/io/ssc_dataset_io.h"
#include "inference/ssc_test_frames.h"
#include "test_paths.h"

namespace foresight {
namespace {

using test::WallFrame;

TEST(SscGridEncoder, WallGivesSurfaceFreeOccludedAndUnseen) {
  WallFrame w;
  SscGridEncoderConfig cfg;
  // A hole of invalid pixels in the image centre: voxels projecting there are unseen.
  for (int v = 230; v < 250; ++v) {
    for (int u = 310; u < 330; ++u) w.depth.at(u, v) = 0.0f;
  }
  const std::vector<uint8_t> code = encodeSscGrid(w.depth, w.K, w.T, w.volume, cfg);
  ASSERT_EQ(code.size(), size_t(kSscCoarseCount));
  // Volume: a = +x from 0, c = −y from y = 2.4, bottom at z = −0.08; the wall x = 3.01 lies in
  // coarse slice i = 37.
  int surface = 0, free_ = 0, occluded = 0, unseen = 0;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 36; ++j) {
      for (int k = 0; k < 60; ++k) {
        const uint8_t c = code[size_t(SscVolume::coarseIndex(i, j, k))];
        const double x = (i + 0.5) * 0.08, y = 2.4 - (k + 0.5) * 0.08, z = -0.08 + (j + 0.5) * 0.08;
        const double depth = x - 0.01, right = -y, down = 1.2 - z;
        const double u = 320.0 * right / depth + 320.0, v = 320.0 * down / depth + 240.0;
        const bool inside = depth > 0 && u > 1 && u < 639 && v > 1 && v < 479;
        const bool outside = depth <= 0 || u < -1 || u > 641 || v < -1 || v > 481;
        const bool hole = inside && u >= 310 && u < 330 && v >= 230 && v < 250;
        const bool near_hole = u >= 309 && u < 331 && v >= 229 && v < 251;
        if (i == 37 && inside && !near_hole) {
          EXPECT_EQ(c, kGridSurface) << i << ' ' << j << ' ' << k;
          ++surface;
        } else if (hole && !(i == 37)) {
          if (u > 311 && u < 329 && v > 231 && v < 249) {
            EXPECT_EQ(c, kGridUnseen);
          }
        } else if (inside && !near_hole && i != 37) {
          const double s = (3.0 - depth) / cfg.truncation_m;
          EXPECT_EQ(c, gridCodeOfDistance(s)) << i << ' ' << j << ' ' << k;
          EXPECT_NEAR(gridDistanceOfCode(c), std::clamp(s, -1.0, 1.0), 1.0 / 253 + 1e-12);
          (s > 0 ? free_ : occluded) += 1;
        } else if (outside) {
          EXPECT_EQ(c, kGridUnseen) << i << ' ' << j << ' ' << k;
          ++unseen;
        }
      }
    }
  }
  EXPECT_GT(surface, 500);
  EXPECT_GT(free_, 20000);
  EXPECT_GT(occluded, 20000);
  EXPECT_GT(unseen, 20000);
}

TEST(SscGridEncoder, CodesRoundTripAndDoNotDependOnTheThreadCount) {
  for (double s : {-1.0, -0.5, 0.0, 0.3, 1.0}) {
    EXPECT_NEAR(gridDistanceOfCode(gridCodeOfDistance(s)), s, 1.0 / 253 + 1e-12);
  }
  EXPECT_EQ(gridCodeOfDistance(-7.0), 2);
  EXPECT_EQ(gridCodeOfDistance(7.0), 255);
  WallFrame w;
  for (int v = 100; v < 300; ++v) {
    for (int u = 200; u < 400; ++u) w.depth.at(u, v) = 1.5f + 0.001f * float(u + v);
  }
  SscGridEncoderConfig one, three;
  one.num_threads = 1;
  three.num_threads = 3;
  EXPECT_EQ(encodeSscGrid(w.depth, w.K, w.T, w.volume, one),
            encodeSscGrid(w.depth, w.K, w.T, w.volume, three));
}

std::vector<SscSample> randomSamples(int n, uint64_t seed) {
  std::vector<SscSample> out;
  for (int s = 0; s < n; ++s) {
    SscSample x;
    x.scene_seed = 40 + uint64_t(s);
    x.frame = s;
    x.T_W_C = test::cameraPose(Vec3d(0.3 * s, -1.1, 1.4), 0.7 * s, 0.1);
    x.volume = placeSscVolume(x.T_W_C, SscPlacementConfig{}, 0.08);
    for (int64_t l = 0; l < kSscCoarseCount; ++l) {
      const uint64_t h = hash64(seed, uint64_t(s), uint64_t(l));
      // Long runs, as in real volumes, plus noise.
      x.grid.push_back(uint8_t((l / 97) % 3 == 0 ? 0 : h & 0xff));
      x.labels.push_back(uint8_t((h >> 8) % 13 == 12 ? kUnknownLabel : (h >> 8) % 13));
      x.eval_mask.push_back(uint8_t((h >> 16) & 1));
    }
    out.push_back(std::move(x));
  }
  return out;
}

SscDatasetManifest manifestFor(const std::string& file, int samples, uint32_t crc) {
  SscDatasetManifest m;
  m.seed = 40;
  m.frames_per_scene = samples;
  m.config_yaml = "seed: 1\n";
  m.scenes.push_back({40, "apartment", "train", file, samples, crc});
  return m;
}

TEST(SscDataset, ShardsAndManifestsRoundTripExactly) {
  test::TempDir dir;
  const auto samples = randomSamples(3, 5);
  const uint32_t crc = writeSscShard(dir.path() / "a.fssd", samples);
  writeSscManifest(dir.path(), manifestFor("a.fssd", 3, crc));
  const SscDataset d = loadSscDataset(dir.path(), "train");
  ASSERT_EQ(d.samples.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.samples[i].scene_seed, samples[i].scene_seed);
    EXPECT_EQ(d.samples[i].frame, samples[i].frame);
    EXPECT_EQ(d.samples[i].T_W_C.matrix(), samples[i].T_W_C.matrix());
    EXPECT_EQ(d.samples[i].volume.origin_W(), samples[i].volume.origin_W());
    for (int n = 0; n < 3; ++n) {
      EXPECT_EQ(d.samples[i].volume.worldAxis(n), samples[i].volume.worldAxis(n));
      EXPECT_EQ(d.samples[i].volume.sign(n), samples[i].volume.sign(n));
    }
    EXPECT_EQ(d.samples[i].grid, samples[i].grid);
    EXPECT_EQ(d.samples[i].labels, samples[i].labels);
    EXPECT_EQ(d.samples[i].eval_mask, samples[i].eval_mask);
  }
  EXPECT_EQ(d.manifest.samples("train"), 3);
  EXPECT_EQ(d.manifest.config_yaml, "seed: 1\n");
  EXPECT_TRUE(loadSscDataset(dir.path(), "val").samples.empty());
}

TEST(SscDataset, DepthIsQuantisedToAnEighthOfAMillimetre) {
  DepthImage d(5, 1);
  d.data = {0.0f, 1.23456f, 8.19f, 8.2f, std::nanf("")};
  const DepthImage q = quantizeSscDepth(d);
  EXPECT_EQ(q.data[0], 0.0f);
  EXPECT_NEAR(q.data[1], 1.23456, kSscDepthQuantumM / 2 + 1e-7);
  EXPECT_NE(q.data[1], d.data[1]);
  EXPECT_NEAR(q.data[2], 8.19, kSscDepthQuantumM / 2 + 1e-6);
  EXPECT_EQ(q.data[3], 0.0f);  // beyond 65535 steps: invalid
  EXPECT_EQ(q.data[4], 0.0f);
  EXPECT_EQ(quantizeSscDepth(q).data, q.data);
}

TEST(SscDataset, ManifestsKeepEachScenesScaleAndTheViewpointSettings) {
  SscDatasetManifest m = manifestFor("a.fssd", 3, 7);
  m.scenes.push_back({41, "house", "val", "b.fssd", 3, 8, 1.6});
  m.viewpoints = {{"tilt_sigma_deg", 7.5}, {"doorway_fraction", 0.25}};
  const SscDatasetManifest r = parseSscManifest(sscManifestJson(m), "manifest.json");
  ASSERT_EQ(r.scenes.size(), 2u);
  EXPECT_EQ(r.scenes[0].size_scale, 1.0);
  EXPECT_EQ(r.scenes[1].size_scale, 1.6);
  EXPECT_EQ(r.scenes[1].preset, "house");
  ASSERT_EQ(r.viewpoints.size(), 2u);
  double tilt = 0, door = 0;
  for (const auto& [k, v] : r.viewpoints) (k == "tilt_sigma_deg" ? tilt : door) = v;
  EXPECT_EQ(tilt, 7.5);
  EXPECT_EQ(door, 0.25);

  // A manifest written before the scale and the settings were recorded still reads: scale 1.
  auto j = nlohmann::json::parse(sscManifestJson(manifestFor("a.fssd", 3, 7)));
  ASSERT_FALSE(j.contains("viewpoints"));
  j["scenes"][0].erase("size_scale");
  const SscDatasetManifest old = parseSscManifest(j.dump(), "old.json");
  EXPECT_EQ(old.scenes.at(0).size_scale, 1.0);
  EXPECT_TRUE(old.viewpoints.empty());
}

void expectInvalid(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

TEST(SscDataset, StoredDepthRoundTripsAndMustMatchTheManifest) {
  test::TempDir dir;
  auto samples = randomSamples(2, 3);
  const CameraIntrinsics K = CameraIntrinsics::fromHorizontalFov(32, 24, M_PI / 2);
  for (size_t s = 0; s < samples.size(); ++s) {
    samples[s].depth = DepthImage(K.width, K.height);
    for (size_t p = 0; p < samples[s].depth.size(); ++p) {
      const uint64_t h = hash64(17, s, p);
      samples[s].depth.data[p] = h % 7 == 0 ? 0.0f : float(0.1 + double(h % 100000) * 1e-4);
    }
  }
  const uint32_t crc = writeSscShard(dir.path() / "a.fssd", samples);
  SscDatasetManifest m = manifestFor("a.fssd", 2, crc);
  m.with_depth = true;
  m.intrinsics = K;
  m.encoder.margin_m = 0.04;
  writeSscManifest(dir.path(), m);
  const SscDataset d = loadSscDataset(dir.path(), "train");
  EXPECT_TRUE(d.manifest.with_depth);
  EXPECT_EQ(d.manifest.intrinsics.width, 32);
  EXPECT_EQ(d.manifest.intrinsics.fx, K.fx);
  EXPECT_EQ(d.manifest.encoder.margin_m, 0.04);
  ASSERT_EQ(d.samples.size(), 2u);
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(d.samples[s].depth.width, 32);
    EXPECT_EQ(d.samples[s].depth.data, quantizeSscDepth(samples[s].depth).data);
    EXPECT_EQ(d.samples[s].grid, samples[s].grid);
  }
  // Depth-less samples under a manifest that promises depth (and the reverse) name the shard.
  const uint32_t crc2 = writeSscShard(dir.path() / "b.fssd", randomSamples(1, 4));
  m.scenes = {{41, "house", "train", "b.fssd", 1, crc2}};
  writeSscManifest(dir.path(), m);
  expectInvalid([&] { loadSscDataset(dir.path(), "train"); }, {"b.fssd", "32x24"});
  m.with_depth = false;
  m.scenes = {{40, "apartment", "train", "a.fssd", 2, crc}};
  writeSscManifest(dir.path(), m);
  expectInvalid([&] { loadSscDataset(dir.path(), "train"); }, {"a.fssd", "with_depth false"});
}

TEST(SscDataset, MismatchedVersionsAndDamagedFilesAreClearErrors) {
  test::TempDir dir;
  const auto samples = randomSamples(2, 9);
  const uint32_t crc = writeSscShard(dir.path() / "a.fssd", samples);
  writeSscManifest(dir.path(), manifestFor("a.fssd", 2, crc));
  const std::string manifest = readFile(dir.path() / "manifest.json");
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string m = manifest;
    const size_t at = m.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    m.replace(at, from.size(), to);
    writeFileAtomic(dir.path() / "manifest.json", m);
  };
  const std::string file = (dir.path() / "manifest.json").string();
  edit("\"format_version\": 2", "\"format_version\": 1");
  expectInvalid([&] { readSscManifest(dir.path()); }, {file, "format_version is 1", "reads 2"});
  edit("\"grid_encoding_version\": 1", "\"grid_encoding_version\": 7");
  expectInvalid([&] { readSscManifest(dir.path()); }, {file, "grid_encoding_version is 7"});
  edit("\"split\": \"train\"", "\"split\": \"holdout\"");
  expectInvalid([&] { readSscManifest(dir.path()); }, {file, "scenes[0].split", "holdout"});
  edit("\"seed\": 40,\n", "");
  expectInvalid([&] { readSscManifest(dir.path()); }, {file, "missing field 'seed'"});
  writeFileAtomic(dir.path() / "manifest.json", "{ not json");
  expectInvalid([&] { readSscManifest(dir.path()); }, {file, "not valid JSON"});
  writeFileAtomic(dir.path() / "manifest.json", manifest);

  // A changed byte: the CRC names the shard; a truncated shard read directly says so.
  std::string shard = readFile(dir.path() / "a.fssd");
  std::string damaged = shard;
  damaged[damaged.size() / 2] ^= 0x5a;
  writeFileAtomic(dir.path() / "a.fssd", damaged);
  expectInvalid([&] { loadSscDataset(dir.path(), "train"); }, {"a.fssd", "CRC-32"});
  writeFileAtomic(dir.path() / "a.fssd", shard.substr(0, shard.size() - 100));
  expectInvalid([&] { readSscShard(dir.path() / "a.fssd"); }, {"a.fssd", "truncated"});
  std::string bad = shard;
  bad[0] = 'X';
  writeFileAtomic(dir.path() / "a.fssd", bad);
  expectInvalid([&] { readSscShard(dir.path() / "a.fssd"); }, {"a.fssd", "bad magic"});
  std::filesystem::remove(dir.path() / "a.fssd");
  expectInvalid([&] { loadSscDataset(dir.path(), "train"); }, {"a.fssd", "cannot open"});
}

}  // namespace
}  // namespace foresight
