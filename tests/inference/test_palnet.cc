// PALNet in libtorch against the reference outputs in shared/models (golden vectors and one real
// NYU frame), and the weight loader's errors. Needs ../shared; skips without it (CI fails).
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include <fstream>
#include <nlohmann/json.hpp>

#include "foresight/inference/scene_completion_model.h"
#include "foresight/inference/ssc_evaluation.h"
#include "foresight/io/image_io.h"
#include "palnet_module.h"
#include "test_paths.h"

namespace foresight {
namespace {

std::filesystem::path models() { return test::sharedDir() / "models"; }

double maxAbsDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

class PalnetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (test::sharedDir().empty()) return;
    torch::set_num_threads(2);
    net_ = new palnet::Palnet();
    palnet::loadWeights(*net_, models() / "palnet_nyu.pt");
    (*net_)->eval();
  }
  static void TearDownTestSuite() {
    delete net_;
    net_ = nullptr;
  }
  static palnet::Palnet* net_;
};
palnet::Palnet* PalnetTest::net_ = nullptr;

TEST_F(PalnetTest, GoldenLogitsMatchTheReferenceNetwork) {
  FORESIGHT_REQUIRE_SHARED_DIR();
  const auto golden = palnet::readTensorDict(models() / "palnet_golden_out.pt");
  auto g = [&](const char* key) { return golden.at(key).toTensor(); };
  // Inputs by the formulas of palnet_golden.md.
  const int64_t np = 480 * 640, nv = kSscFineCount;
  const auto i = torch::arange(np, torch::kFloat32);
  const auto depth = (1.0 + 2.0 * torch::sigmoid(torch::sin(0.0007 * i))).reshape({1, 1, 480, 640});
  const auto j = torch::arange(nv, torch::kFloat32);
  const auto tsdf = (torch::sin(0.0011 * j) * torch::cos(0.00007 * j)).reshape({1, 1, 240, 144, 240});
  const auto k = torch::arange(np, torch::kInt64);
  auto positions = [&](const torch::Tensor& base) {
    const auto pos = torch::remainder(base * 7919, nv);
    return torch::where(torch::remainder(k, 97) == 0, torch::zeros_like(pos), pos).reshape({1, np});
  };
  const auto pos_a = positions(k), pos_b = positions(torch::div(k, 4, "floor"));
  EXPECT_NEAR(depth.to(torch::kFloat64).sum().item<double>(), g("depth_sum").item<double>(),
              1e-12 * 6.15e5);
  EXPECT_NEAR(tsdf.to(torch::kFloat64).sum().item<double>(), g("tsdf_sum").item<double>(), 1e-9);
  EXPECT_EQ(pos_a.sum().item<int64_t>(), g("position_sum").item<int64_t>());
  EXPECT_EQ(pos_b.sum().item<int64_t>(), g("position_b_sum").item<int64_t>());

  torch::InferenceMode guard;
  const auto ya = (*net_)->forward(depth, tsdf, pos_a);
  const double da = maxAbsDiff(ya, g("logits"));
  std::cout << "case A: max |logit difference| = " << da << "\n";
  EXPECT_LE(da, 1e-3);
  const auto yb = (*net_)->forward(depth, tsdf, pos_b);
  const double db = maxAbsDiff(yb, g("logits_b"));
  std::cout << "case B (colliding pixels): max |logit difference| = " << db << "\n";
  EXPECT_LE(db, 1e-3);
}

struct NyuFrame {
  DepthImage depth;
  CameraIntrinsics K;
  Transform T_W_C = Transform::Identity();
  Vec3d origin;
};

NyuFrame loadNyuFrame() {
  const auto dir = models() / "nyu0001";
  std::ifstream f(dir / "camera.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  NyuFrame n;
  n.K.width = j["width"];
  n.K.height = j["height"];
  n.K.fx = j["fx"];
  n.K.fy = j["fy"];
  // The reference back-projects pixel u at (u − cx); CameraIntrinsics at (u + 0.5 − cx).
  n.K.cx = double(j["cx"]) + 0.5;
  n.K.cy = double(j["cy"]) + 0.5;
  const auto& m = j["T_W_C_float32_row_major"];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) n.T_W_C.matrix()(r, c) = double(float(m[size_t(r * 4 + c)]));
  }
  for (int a = 0; a < 3; ++a) n.origin[a] = double(float(j["vox_origin"][size_t(a)]));
  n.depth = readDepthPng16(dir / "depth_mm.png", 0.001);
  return n;
}

TEST_F(PalnetTest, RealNyuFrameReproducesTheReferenceEncodingAndScores) {
  FORESIGHT_REQUIRE_SHARED_DIR();
  const NyuFrame nyu = loadNyuFrame();
  SscEncoderConfig cfg;
  cfg.margin_m = 0.24;
  cfg.sample_offset = 0.0;  // the reference samples the voxel corner
  const SscInput in =
      encodeSscFrame(nyu.depth, nyu.K, nyu.T_W_C, SscVolume::nyuConvention(nyu.origin), cfg);

  const auto ref = palnet::readTensorDict(models() / "nyu0001" / "reference_encoding.pt");
  const auto ref_tsdf = ref.at("tsdf_m024").toTensor().contiguous();
  const auto ref_pos = ref.at("position").toTensor().contiguous();
  ASSERT_EQ(ref_tsdf.numel(), kSscFineCount);
  const float* rt = ref_tsdf.data_ptr<float>();
  const int64_t* rp = ref_pos.data_ptr<int64_t>();
  // Pixels whose voxel differs, and the voxels they land in (ours and the reference's).
  std::vector<Vec3i> moved;
  for (size_t p = 0; p < in.position.size(); ++p) {
    if (in.position[p] == rp[p]) continue;
    for (int64_t f : {in.position[p], rp[p]}) {
      moved.emplace_back(int(f % 240), int(f / 240 % 144), int(f / 34560));
    }
  }
  int64_t differ = 0, sign_differ = 0, unexplained = 0;
  for (int64_t v = 0; v < kSscFineCount; ++v) {
    if (in.tsdf[size_t(v)] == rt[v]) continue;
    ++differ;
    sign_differ += (in.tsdf[size_t(v)] < 0) != (rt[v] < 0);
    const Vec3i at(int(v / 34560), int(v / 240 % 144), int(v % 240));  // tensor order [a][b][c]
    bool near = false;
    for (const Vec3i& m : moved) near |= (at - m).cwiseAbs().maxCoeff() <= 12;
    unexplained += !near;
  }
  std::cout << "NYU0001: " << differ << " of " << kSscFineCount << " TSDF voxels differ ("
            << sign_differ << " in sign, " << unexplained << " away from a moved pixel), "
            << moved.size() / 2 << " of " << in.position.size() << " pixel indices differ; "
            << in.surface_voxels << " surface voxels (reference 36804)\n";
  // The reference divides the PNG's millimetres in double precision; Foresight's depth images
  // are float32 (1e-7 m rounding). On this frame that moves one back-projected point (pixel
  // (306, 348), 4e-8 m from a voxel face) into the neighbouring voxel, which changes that
  // surface voxel and the distances of ~80 voxels around it — and nothing else.
  EXPECT_LE(moved.size() / 2, 1u);
  EXPECT_NEAR(double(in.surface_voxels), 36804.0, 1.0);
  EXPECT_LE(differ, 100);
  EXPECT_EQ(unexplained, 0);

  // The network on our encoding, scored with our masks against the frame's labels.
  torch::InferenceMode guard;
  const auto depth = torch::from_blob(const_cast<float*>(in.depth.data()), {1, 1, 480, 640},
                                      torch::kFloat32);
  const auto tsdf = torch::from_blob(const_cast<float*>(in.tsdf.data()), {1, 1, 240, 144, 240},
                                     torch::kFloat32);
  const auto pos = torch::from_blob(const_cast<int64_t*>(in.position.data()), {1, 480 * 640},
                                    torch::kInt64);
  const auto logits = (*net_)->forward(depth, tsdf, pos);
  const auto ref_out = palnet::readTensorDict(models() / "nyu0001" / "reference_logits.pt");
  std::cout << "NYU0001: max |logit difference| to the reference = "
            << maxAbsDiff(logits, ref_out.at("logits").toTensor()) << "\n";

  std::vector<uint8_t> labels(static_cast<size_t>(kSscCoarseCount));
  {
    std::ifstream f(models() / "nyu0001" / "labels_60.bin", std::ios::binary);
    std::vector<char> raw((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_EQ(int64_t(raw.size()), kSscCoarseCount);
    // File order [kz][ky][kx]; ours [i = kx][j = ky][k = kz].
    for (int kz = 0; kz < 60; ++kz) {
      for (int ky = 0; ky < 36; ++ky) {
        for (int kx = 0; kx < 60; ++kx) {
          labels[size_t(SscVolume::coarseIndex(kx, ky, kz))] =
              uint8_t(raw[size_t(kz * 2160 + ky * 60 + kx)]);
        }
      }
    }
  }
  const auto argmax = logits.argmax(1).to(torch::kUInt8).contiguous();
  const std::vector<uint8_t> predicted(argmax.data_ptr<uint8_t>(),
                                       argmax.data_ptr<uint8_t>() + kSscCoarseCount);
  const SscCoarseMasks masks = coarseEvaluationMasks(in.tsdf);
  const auto ref_mask = ref_out.at("eval_mask_thesis").toTensor().contiguous();
  int64_t ours = 0, theirs = 0, mask_differ = 0;
  for (int64_t l = 0; l < kSscCoarseCount; ++l) {
    // The reference's get_nonempty2 drops label-255 voxels, then puts back blocks with more
    // than two surface voxels (tsdf_lr == 1) whatever their label; the metrics ignore 255.
    const bool a = masks.nonempty[size_t(l)] &&
                   (labels[size_t(l)] != kUnknownLabel || !masks.occluded[size_t(l)]);
    const bool b = ref_mask.data_ptr<uint8_t>()[l] != 0;
    ours += a;
    theirs += b;
    mask_differ += a != b;
  }
  std::cout << "NYU0001: thesis mask " << ours << " voxels (reference " << theirs << ", "
            << mask_differ << " differ)\n";
  EXPECT_LE(mask_differ, 2);
  SscConfusion c;
  c.add(predicted, labels, masks.nonempty);
  const SscScores s = scoreSsc(c);
  std::cout << "NYU0001: SC precision " << 100 * s.sc_precision << " recall " << 100 * s.sc_recall
            << " IoU " << 100 * s.sc_iou << ", mIoU " << 100 * s.miou << " over "
            << s.classes_present << " classes\n";
  EXPECT_NEAR(100 * s.sc_iou, 79.1, 0.5);
  EXPECT_NEAR(100 * s.miou, 33.6, 0.5);
  EXPECT_EQ(s.classes_present, 7);
}

// ---- The loader's errors, through the public factory.

std::string loadError(const std::filesystem::path& weights) {
  SceneCompletionModelConfig c;
  c.model = "palnet";
  c.weights = weights.string();
  return test::invalidArgumentMessage([&] { loadSceneCompletionModel(c); });
}

void writeDict(const std::filesystem::path& path, const c10::impl::GenericDict& d) {
  const std::vector<char> bytes = torch::pickle_save(d);
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

TEST(PalnetWeights, MissingAndCorruptFilesAreClearErrors) {
  test::TempDir dir;
  const auto missing = dir.path() / "none.pt";
  EXPECT_NE(loadError(missing).find(missing.string() + ": cannot open"), std::string::npos)
      << loadError(missing);
  EXPECT_NE(loadError(dir.path()).find(": is a folder, expected a weight file"), std::string::npos)
      << loadError(dir.path());  // was libstdc++'s "basic_filebuf::underflow error"
  const auto corrupt = dir.path() / "corrupt.pt";
  std::ofstream(corrupt) << "this is not a weight file";
  EXPECT_NE(loadError(corrupt).find("corrupt.pt: not a readable torch weight file"),
            std::string::npos)
      << loadError(corrupt);
  const auto tensor = dir.path() / "tensor.pt";
  const std::vector<char> bytes = torch::pickle_save(torch::ones({3}));
  std::ofstream(tensor, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  EXPECT_NE(loadError(tensor).find("expected a dict"), std::string::npos) << loadError(tensor);
}

TEST(PalnetWeights, WrongArchitectureNamesTheTensor) {
  FORESIGHT_REQUIRE_SHARED_DIR();
  const auto original = palnet::readTensorDict(models() / "palnet_nyu.pt");
  test::TempDir dir;
  auto variant = [&](const std::string& drop, const std::string& add, const torch::Tensor& t) {
    c10::impl::GenericDict d(c10::StringType::get(), c10::TensorType::get());
    for (const auto& e : original) {
      if (e.key().toStringRef() != drop) d.insert(e.key(), e.value());
    }
    if (!add.empty()) d.insert_or_assign(add, t);
    const auto path = dir.path() / "variant.pt";
    writeDict(path, d);
    return loadError(path);
  };
  EXPECT_NE(variant("fc12.bias", "", {}).find("missing tensor 'fc12.bias'"), std::string::npos)
      << variant("fc12.bias", "", {});
  EXPECT_NE(variant("", "extra.weight", torch::zeros({2})).find("unexpected tensor 'extra.weight'"),
            std::string::npos);
  const std::string shape = variant("", "pool1.weight", torch::zeros({8, 6, 4, 4, 4}));
  EXPECT_NE(shape.find("'pool1.weight' has shape [8, 6, 4, 4, 4], PALNet expects [8, 6, 7, 7, 7]"),
            std::string::npos)
      << shape;
  const std::string dtype = variant("", "fc12.bias", torch::zeros({12}, torch::kFloat64));
  EXPECT_NE(dtype.find("'fc12.bias' is Double, expected float32"), std::string::npos) << dtype;
  // A NaN in one weight loaded and scored 0 with exit 0; now the tensor is named.
  torch::Tensor bias = original.at("fc12.bias").toTensor().clone();
  bias[3] = std::nan("");
  const std::string nan = variant("fc12.bias", "fc12.bias", bias);
  EXPECT_NE(nan.find("tensor 'fc12.bias' holds 1 non-finite values"), std::string::npos) << nan;
}

// The thesis's golden files deflate their entries (PyTorch itself stores them): the check
// inflates an entry to test its CRC, and damaged deflated data are caught too.
TEST(PalnetWeights, ADeflatedArchiveIsInflatedToCheckItsChecksums) {
  FORESIGHT_REQUIRE_SHARED_DIR();
  const auto golden = models() / "nyu0001" / "reference_encoding.pt";
  std::ifstream in(golden, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NO_THROW(palnet::readTensorDict(golden));  // deflated and intact: read
  test::TempDir dir;
  // A byte inside the first entry's deflated data (after its 30-byte header and name).
  const size_t name_len = size_t(uint8_t(bytes[26])) | size_t(uint8_t(bytes[27])) << 8;
  ASSERT_EQ(bytes[8], '\x08') << "the golden file's first entry is deflated";
  bytes[30 + name_len + 5] ^= 0x20;
  const auto damaged = dir.path() / "damaged.pt";
  std::ofstream(damaged, std::ios::binary) << bytes;
  const std::string e = loadError(damaged);
  EXPECT_NE(e.find("damaged.pt: damaged weight file (zip archive): entry '"), std::string::npos) << e;
}

TEST(PalnetWeights, ADamagedArchiveIsCaughtByItsChecksums) {
  test::TempDir dir;
  c10::impl::GenericDict d(c10::StringType::get(), c10::TensorType::get());
  d.insert("a", torch::full({4}, 1.0f));
  std::vector<char> bytes = torch::pickle_save(d);
  auto writeBytes = [&](const std::filesystem::path& p, const std::string& b) {
    std::ofstream(p, std::ios::binary).write(b.data(), std::streamsize(b.size()));
    return p;
  };
  const std::string good(bytes.begin(), bytes.end());
  // libtorch itself reads a changed tensor byte without a word (the entry is stored raw).
  std::string changed = good;
  const std::string one("\x00\x00\x80\x3f", 4);
  const size_t at = changed.find(one);
  ASSERT_NE(at, std::string::npos);
  changed[at + 3] = '\x40';  // 1.0f -> 2.0f
  std::string e = loadError(writeBytes(dir.path() / "changed.pt", changed));
  EXPECT_NE(e.find("changed.pt: damaged weight file (zip archive): entry '"), std::string::npos) << e;
  EXPECT_NE(e.find("fails its CRC-32 check"), std::string::npos) << e;
  e = loadError(writeBytes(dir.path() / "cut.pt", good.substr(0, good.size() - 30)));
  EXPECT_NE(e.find("cut.pt: damaged weight file (zip archive): no end-of-central-directory"),
            std::string::npos) << e;
  // Every truncation is an error, never a crash.
  for (size_t n = 4; n < good.size(); n += 7) {
    EXPECT_NE(loadError(writeBytes(dir.path() / "t.pt", good.substr(0, n))).find("t.pt: "),
              std::string::npos) << n;
  }
  // The untouched file passes the check and reaches the architecture check.
  e = loadError(writeBytes(dir.path() / "good.pt", good));
  EXPECT_NE(e.find("missing tensor"), std::string::npos) << e;
}

TEST(EvalSscCommand, ScoresPalnetOnAGeneratedHouseAndWritesItsTables) {
  FORESIGHT_REQUIRE_SHARED_DIR();
  test::TempDir tmp;
  const std::string cmd = std::string(FORESIGHT_CLI_PATH) +
                          " eval-ssc --preset apartment --scenes 1 --frames-per-scene 1 "
                          "--model palnet --weights " +
                          (models() / "palnet_nyu.pt").string() + " --out " +
                          tmp.path().string() + " > " + (tmp.path() / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream summary(tmp.path() / "summary.csv");
  std::string header, row;
  std::getline(summary, header);
  std::getline(summary, row);
  EXPECT_EQ(header.rfind("model,forward_offset_m,region,frames,evaluated_voxels,sc_precision", 0), 0u);
  EXPECT_EQ(row.rfind("palnet,0,evaluated,1,", 0), 0u) << row;
  // Every region is scored; the thesis's voxels lie in view, so they and the voxels out of view
  // are disjoint parts of the volume, and the volume reaches past the camera's view.
  std::map<std::string, long> voxels;
  for (std::string line = row; !line.empty(); line.clear(), std::getline(summary, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 5u) << line;
    voxels[f[2]] = std::stol(f[4]);
  }
  ASSERT_EQ(voxels.size(), 3u);
  EXPECT_GT(voxels["evaluated"], 0);
  EXPECT_GT(voxels["out_of_view"], 0);
  EXPECT_GE(voxels["volume"], voxels["evaluated"] + voxels["out_of_view"]);
  for (const char* f : {"frames.csv", "summary.md", "config.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(tmp.path() / f)) << f;
  }
}

TEST(FusionStudyCommand, AShortTourIsReproducibleAndWritesEveryOutput) {
  FORESIGHT_REQUIRE_SHARED_DIR();
  test::TempDir tmp;
  auto runOnce = [&](const std::string& name) {
    const auto out = tmp.path() / name;
    const std::string cmd = std::string(FORESIGHT_CLI_PATH) +
                            " fusion-study --preset apartment --max-duration 3 --sample-period 1 "
                            "--model palnet --weights " +
                            (models() / "palnet_nyu.pt").string() + " --out " + out.string() +
                            " > " + (tmp.path() / (name + ".log")).string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return out;
  };
  const auto a = runOnce("a"), b = runOnce("b");
  for (const char* f : {"config.yaml", "metrics.csv", "summary.md", "metrics.png",
                        "ground_truth.png", "measured.png", "predicted_weighted.png",
                        "predicted_scfusion.png"}) {
    EXPECT_TRUE(std::filesystem::exists(a / f)) << f;
  }
  auto read = [](const std::filesystem::path& p) {
    std::ifstream f(p);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  const std::string metrics = read(a / "metrics.csv");
  EXPECT_EQ(metrics, read(b / "metrics.csv")) << "same config and seed, same record";
  // 4 completions (t = 0, 1, 2, 3 s) fused: the predicted maps hold voxels, SCFusion no free.
  EXPECT_NE(read(a / "summary.md").find("4 scene completions"), std::string::npos);
  EXPECT_NE(metrics.find("3.00,scfusion,predicted,all,"), std::string::npos);
}

}  // namespace
}  // namespace foresight
