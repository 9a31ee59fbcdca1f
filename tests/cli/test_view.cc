// The replay page (`explore --view`, `foresight view`) opened as a user opens it: from file://
// in a real headless Chromium (Debian's `chromium`, WebGL through SwiftShader). It must draw
// without a JavaScript error, show what the record holds (path points, voxels — counted here
// from the record's own files, not from the replay's), and change with the slider. Skips where
// Chromium is absent, unless FORESIGHT_REQUIRE_CHROMIUM is set (as .ci/run does).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cmath>
#include <cstring>
#include <regex>
#include <set>
#include <sstream>

#include "foresight/common/atomic_file.h"
#include "foresight/io/image_io.h"
#include "foresight/io/map_io.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/pipeline/config.h"
#include "foresight/scenes/ground_truth.h"
#include "test_paths.h"

namespace foresight {
namespace {

int run(const std::string& cmd, const std::filesystem::path& log) {
  return std::system((cmd + " > " + log.string() + " 2>&1").c_str());
}

std::string chromium() {
  for (const char* c : {"chromium", "chromium-browser"}) {
    if (std::system(("command -v " + std::string(c) + " > /dev/null 2>&1").c_str()) == 0) return c;
  }
  return "";
}

// Rows of a record CSV file.
size_t csvRows(const std::filesystem::path& f) {
  std::istringstream in(readFile(f));
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n - 1;
}

// Predicted-occupied voxels of predicted_map.ply (x y z float, r g b uchar, log_odds float,
// label uchar per vertex, binary little-endian).
size_t predictedOccupied(const std::filesystem::path& ply, const VoxelBox& box, double voxel_m) {
  const std::string b = readFile(ply);
  const size_t h = b.find("end_header\n");
  EXPECT_NE(h, std::string::npos);
  const std::string head = b.substr(0, h);
  std::smatch m;
  EXPECT_TRUE(std::regex_search(head, m, std::regex("element vertex ([0-9]+)"))) << head;
  const size_t n = std::stoul(m[1]);
  const char* p = b.data() + h + 11;
  EXPECT_EQ(b.size() - (h + 11), n * 20);
  size_t occupied = 0;
  for (size_t i = 0; i < n; ++i) {
    float xyz[3], log_odds;
    std::memcpy(xyz, p + 20 * i, 12);
    std::memcpy(&log_odds, p + 20 * i + 15, 4);
    const Vec3i v(int(std::floor(xyz[0] / voxel_m)), int(std::floor(xyz[1] / voxel_m)),
                  int(std::floor(xyz[2] / voxel_m)));
    occupied += log_odds > 0 && box.contains(v);
  }
  return occupied;
}

struct PageState {
  std::string stats, errors;
};

PageState dumpPage(const std::string& browser, const std::filesystem::path& index, double t,
                   const std::filesystem::path& tmp, const std::string& tag) {
  const auto dom = tmp / ("dom_" + tag + ".html");
  const std::string cmd = "timeout 120 " + browser +
                          " --headless=new --no-sandbox --use-angle=swiftshader "
                          "--enable-unsafe-swiftshader --user-data-dir=" + (tmp / "profile").string() +
                          " --virtual-time-budget=5000 --dump-dom 'file://" + index.string() +
                          "#t=" + std::to_string(t) + "' > " + dom.string() + " 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string html = readFile(dom);
  PageState s;
  std::smatch m;
  if (std::regex_search(html, m, std::regex("<pre id=\"stats\">([^<]*)</pre>"))) s.stats = m[1];
  if (std::regex_search(html, m, std::regex("<div id=\"errors\">([^<]*)</div>"))) s.errors = m[1];
  return s;
}

long statNumber(const std::string& stats, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(stats, m, std::regex(key + " ([0-9]+)"))) return -1;
  return std::stol(m[1]);
}

TEST(ReplayView, OpensInHeadlessChromiumShowsTheRecordAndFollowsTheSlider) {
  const std::string browser = chromium();
  if (browser.empty()) {
    if (std::getenv("FORESIGHT_REQUIRE_CHROMIUM")) FAIL() << "FORESIGHT_REQUIRE_CHROMIUM is set but chromium is not installed";
    GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
  }
  test::TempDir tmp;
  const auto rec = tmp.path() / "rec";
  ASSERT_EQ(run(std::string(FORESIGHT_CLI_PATH) +
                    " explore --preset apartment --size-scale 0.8 --approach conservative --model "
                    "unet2d --weights " + (test::sourceDir() / "models/unet2d.pt").string() +
                    " --duration 12 --view --out " + rec.string(),
                tmp.path() / "explore.log"), 0)
      << readFile(tmp.path() / "explore.log");
  const auto index = rec / "view" / "index.html";
  ASSERT_TRUE(std::filesystem::exists(index));
  for (const char* f : {"three.min.js", "OrbitControls.js", "replay_data.js"}) {
    EXPECT_TRUE(std::filesystem::exists(rec / "view" / f)) << f;
  }

  // What the record holds inside the scene's ground-truth box (what the replay draws), counted
  // from its own files: the map file and the predicted map's PLY.
  const size_t path_points = csvRows(rec / "trajectory.csv");
  const ForesightConfig config = loadConfig(rec / "config.yaml");
  const VoxelBox box =
      computeGroundTruth(resolveScene(config.scene), config.ground_truth).occupancy.box;
  const TsdfMap measured = readTsdfMapFile(rec / "measured_map.fsmap");
  size_t occupied = 0;
  for (const Vec3i& b : measured.layer().sortedBlockIndices()) {
    const auto& voxels = measured.layer().block(b)->voxels;
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      occupied += box.contains(voxelOfLocal(b, i)) &&
                  measured.stateOf(voxels[size_t(i)], measured.scoringOccupiedDistance()) ==
                      VoxelState::kOccupied;
    }
  }
  const size_t predicted =
      predictedOccupied(rec / "predicted_map.ply", box, config.ground_truth.voxel_size_m);
  ASSERT_GT(occupied, 1000u);
  ASSERT_GT(predicted, 100u);

  const PageState early = dumpPage(browser, index, 1.0, tmp.path(), "early");
  const PageState late = dumpPage(browser, index, 12.0, tmp.path(), "late");
  for (const PageState* s : {&early, &late}) {
    ASSERT_FALSE(s->stats.empty()) << "the page did not finish loading";
    EXPECT_EQ(s->errors, "") << s->errors;
    EXPECT_EQ(statNumber(s->stats, "errors"), 0) << s->stats;
    EXPECT_EQ(statNumber(s->stats, "path points"), long(path_points)) << s->stats;
    EXPECT_EQ(statNumber(s->stats, "measured voxels"), long(occupied)) << s->stats;
    EXPECT_EQ(statNumber(s->stats, "predicted voxels"), long(predicted)) << s->stats;
  }
  // The slider shows the map as it was: fewer voxels and path points early than at the end,
  // where everything is shown.
  EXPECT_LT(statNumber(early.stats, "shown at t: path"), statNumber(late.stats, "shown at t: path"));
  EXPECT_LT(statNumber(early.stats, "measured"), statNumber(late.stats, "measured"));
  EXPECT_EQ(statNumber(late.stats, "shown at t: path"), long(path_points));
  EXPECT_EQ(statNumber(late.stats, "measured"), long(occupied));

  // Screenshots at both slider positions: drawn (not one flat colour) and different; no
  // JavaScript error on the console.
  std::vector<ColorImage> shots;
  for (double t : {1.0, 12.0}) {
    const auto png = tmp.path() / ("shot_" + std::to_string(int(t)) + ".png");
    const auto log = tmp.path() / ("chromium_" + std::to_string(int(t)) + ".log");
    const std::string cmd = "timeout 120 " + browser +
                            " --headless=new --no-sandbox --use-angle=swiftshader "
                            "--enable-unsafe-swiftshader --enable-logging=stderr --v=0 "
                            "--user-data-dir=" + (tmp.path() / "profile").string() +
                            " --window-size=1000,700 --virtual-time-budget=5000 --screenshot=" +
                            png.string() + " 'file://" + index.string() + "#t=" + std::to_string(t) + "'";
    ASSERT_EQ(run(cmd, log), 0) << readFile(log);
    const std::string console = readFile(log);
    EXPECT_EQ(console.find("Uncaught"), std::string::npos) << console;
    shots.push_back(readPng(png));
  }
  for (const ColorImage& img : shots) {
    std::set<uint32_t> colours;
    for (int v = 0; v < img.height; v += 2) {
      for (int u = 0; u < img.width; u += 2) {
        const Rgb c = img.at(u, v);
        colours.insert(uint32_t(c.r) << 16 | uint32_t(c.g) << 8 | c.b);
      }
    }
    EXPECT_GT(colours.size(), 200u) << "the screenshot is (nearly) blank";
  }
  ASSERT_EQ(shots[0].width, shots[1].width);
  size_t differing = 0;
  for (int v = 0; v < shots[0].height; ++v) {
    for (int u = 0; u < shots[0].width; ++u) differing += !(shots[0].at(u, v) == shots[1].at(u, v));
  }
  EXPECT_GT(differing, size_t(shots[0].width) * shots[0].height / 50)
      << "the two slider positions look alike";
}

TEST(ReplayView, ARecordWithoutReplayVoxelsIsAClearError) {
  test::TempDir tmp;
  writeFileAtomic(tmp.path() / "config.yaml", "seed: 1\n");
  const auto log = tmp.path() / "view.log";
  const int code = run(std::string(FORESIGHT_CLI_PATH) + " view " + tmp.path().string(), log);
  EXPECT_EQ(WEXITSTATUS(code), 2);
  EXPECT_NE(readFile(log).find("replay_voxels.bin: missing"), std::string::npos) << readFile(log);
}

}  // namespace
}  // namespace foresight
