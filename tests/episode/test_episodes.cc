// Regression episodes (ctest label `episode`): short closed-loop runs on a small generated house
// (and one on a large_flat home) that must stay collision-free, reach a coverage floor and
// reproduce their summary exactly.
#include <gtest/gtest.h>

#include "foresight/common/atomic_file.h"
#include "foresight/pipeline/episode.h"
#include "test_paths.h"

namespace foresight {
namespace {

ForesightConfig regressionConfig(const std::string& approach, GainSet gain = GainSet::kConventional,
                                 HousePreset preset = HousePreset::kApartment, uint64_t scene_seed = 1,
                                 double duration_s = 60.0) {
  ForesightConfig c;
  c.scene.generator.preset = preset;
  c.scene.seed = scene_seed;
  c.seed = 1;
  c.approach = approach;
  c.episode.duration_s = duration_s;
  c.episode.eval_period_s = 30.0;
  c.planner.gain.set = gain;
  if (c.needsPrediction()) {
    // The shipped network: the repository alone suffices.
    c.ssc.network.model = "unet2d";
    c.ssc.network.weights = (test::sourceDir() / "models" / "unet2d.pt").string();
    c.ssc.network.num_threads = 1;
  }
  return c;
}

// Coverage floors: measured at 60 s on this scene (conventional 0.811; with the shipped UNet2d:
// conservative 0.858, conservative with the SSC gain 0.855; see the issue notes) minus a margin
// for legitimate changes of the planner or the network. (Before the planner re-valued its kept
// tree on the current maps: 0.783, 0.863, 0.867.) A 60 s episode is sensitive to the
// noise draw alone: the new depth-noise generator moved conventional from 0.878 to 0.783 and the
// SSC gain from 0.814 to 0.867 (same model, another realisation).
void checkEpisode(const std::string& approach, double coverage_floor,
                  GainSet gain = GainSet::kConventional, HousePreset preset = HousePreset::kApartment,
                  uint64_t scene_seed = 1, double duration_s = 60.0) {
  const ForesightConfig c = regressionConfig(approach, gain, preset, scene_seed, duration_s);
  Episode first(c);
  const EpisodeResult a = first.run();
  EXPECT_EQ(a.outcome, "completed");
  EXPECT_TRUE(a.collisions.empty()) << a.collisions.size() << " collisions";
  ASSERT_FALSE(a.coverage.empty());
  EXPECT_GE(a.coverage.back().second, coverage_floor);
  EXPECT_GT(a.path_length_m, 5.0);
  Episode second(c);
  const EpisodeResult b = second.run();
  EXPECT_EQ(episodeSummaryJson(c, a, "s"), episodeSummaryJson(c, b, "s"))
      << "same config and seed must give the same summary";
  // The record: every file of DESIGN.md §11.
  test::TempDir dir;
  first.writeRecord(dir.path(), a);
  for (const char* f : {"config.yaml", "summary.json", "metrics.csv", "trajectory.csv",
                        "collisions.csv", "decisions.csv", "timing.json", "measured_map.fsmap",
                        "measured_surface.ply", "snapshot_scene.png", "snapshot_explorable.png",
                        "snapshot_measured.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
  if (c.ssc.network.enabled()) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "predicted_map.ply"));
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "snapshot_predicted.png"));
    // The instrumentation of DESIGN.md §8: every explore decision made with the predicted map.
    const std::string summary = readFile(dir.path() / "summary.json");
    EXPECT_NE(summary.find("\"completion_instrumentation\""), std::string::npos);
    EXPECT_NE(readFile(dir.path() / "metrics.csv").find(",predicted_unmeasured,"), std::string::npos);
    EXPECT_NE(readFile(dir.path() / "metrics.csv").find(",completed,"), std::string::npos);
  }
}

TEST(RegressionEpisode, Conventional) { checkEpisode("conventional", 0.75); }

TEST(RegressionEpisode, Conservative) { checkEpisode("conservative", 0.75); }

TEST(RegressionEpisode, ConservativeWithTheSscGain) {
  checkEpisode("conservative", 0.75, GainSet::kSsc);
}

TEST(RegressionEpisode, ConservativeWithTheScxGain) {
  checkEpisode("conservative", 0.75, GainSet::kScx);
}

// The thesis-scale testbed: 90 s of the conventional planner on large_flat 101 (a tuning scene,
// never a reported one), where a 900 s episode is the study's unit. Measured 0.309 at 90 s in
// session 9 (0.256 at 30 s); the floor leaves the same kind of margin as the apartment's.
TEST(RegressionEpisode, ConventionalOnALargeFlat) {
  checkEpisode("conventional", 0.26, GainSet::kConventional, HousePreset::kLargeFlat, 101, 90.0);
}

}  // namespace
}  // namespace foresight
