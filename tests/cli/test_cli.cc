// The foresight executable as a user runs it: exit codes, messages, and results that a failing
// command leaves intact.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "foresight/common/atomic_file.h"
#include "cli/cli_runner.h"
#include "test_paths.h"

namespace foresight {
namespace {

using Result = test::CliResult;
Result run(const std::string& args) { return test::runCli(args); }

TEST(Cli, SceneGenerateWritesTheSceneFolder) {
  test::TempDir tmp;
  const auto r = run("scene generate --preset apartment --seed 5 --out " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"scene.yaml", "scene.obj", "labels.json", "scene.ply", "ground_truth.json",
                        "top_down.png"}) {
    EXPECT_TRUE(std::filesystem::exists(tmp.path() / f)) << f;
  }
  const auto info = run("scene info " + tmp.path().string());
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_EQ(info.output, readFile(tmp.path() / "ground_truth.json")) << "same stats both ways";
}

TEST(Cli, BadInputExitsNonZeroNamingTheProblemAndKeepsResults) {
  test::TempDir tmp;
  const auto out = tmp.path() / "out";
  ASSERT_EQ(run("scene generate --seed 1 --out " + out.string()).code, 0);
  const std::string before = readFile(out / "scene.yaml");

  std::ofstream(tmp.path() / "bad.yaml") << "scene:\n  size_scale: 9\n";
  auto r = run("scene generate --config " + (tmp.path() / "bad.yaml").string() + " --out " +
               out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.yaml: scene.size_scale: got 9, allowed [0.7, 1.6]"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(readFile(out / "scene.yaml"), before) << "a failed run must not touch results";

  r = run("scene generate --preset castle --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--preset: got 'castle', allowed: apartment, house, office"),
            std::string::npos)
      << r.output;

  r = run("scene info " + (tmp.path() / "nothing").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("nothing"), std::string::npos) << r.output;

  // Usage errors exit 2 like every other user error (CLI11's own codes were 104-114).
  r = run("scene generate");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;

  r = run("no-such-command");
  EXPECT_EQ(r.code, 2);

  // A negative seed is refused, not wrapped to 2^64 - 1.
  r = run("scene generate --seed -1 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--seed"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(out / "scene.yaml"), before);
  r = run("explore --seed -3 --duration 0.1 --out " + (tmp.path() / "episode").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--seed"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "episode"));
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos);
  }
}

TEST(Cli, EvalSscNeedsAModelAndReadableWeights) {
  test::TempDir tmp;
  const auto out = tmp.path() / "eval";
  auto r = run("eval-ssc --scenes 1 --frames-per-scene 1 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no scene-completion model: pass --model palnet --weights FILE"),
            std::string::npos)
      << r.output;
  r = run("eval-ssc --model palnet --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--weights: give one weight file per --model other than 'none'"),
            std::string::npos)
      << r.output;
  const auto missing = tmp.path() / "missing.pt";
  r = run("eval-ssc --model palnet --weights " + missing.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(missing.string() + ": cannot open the weight file"), std::string::npos)
      << r.output;
  r = run("eval-ssc --model sscnet --weights x.pt --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("'sscnet' is not a model; allowed: none, palnet"), std::string::npos)
      << r.output;
  // 'none' is a model for an episode, not for commands that score or time one: a user message,
  // not the internal check that aborted before.
  for (const std::string& cmd : {"eval-ssc --model none --weights x.pt --out " + out.string(),
                                std::string("bench ssc --model none --weights x.pt")}) {
    r = run(cmd);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.output.find("--model: 'none' runs no network"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal check"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written before the inputs are valid";
}

TEST(Cli, ModelNoneTakesNoWeightFile) {
  // `--model none` alone runs the episode without a network (it asked for one weight file per
  // --model before); a network beside it still needs its file.
  test::TempDir tmp;
  const auto out = tmp.path() / "ep";
  auto r = run("explore --preset apartment --size-scale 0.8 --model none --duration 0.5 --out " +
               out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json")) << r.output;
  std::filesystem::remove_all(out);
  r = run("explore --model none --model unet2d --duration 0.5 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--weights: give one weight file per --model other than 'none' (2 "
                          "models, 1 of them networks, 0 weight files)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, ExploreRejectsBadApproachesAndMissingModelsBeforeWriting) {
  test::TempDir tmp;
  const auto out = tmp.path() / "ep";
  auto r = run("explore --approach reckless --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("approach: got 'reckless', allowed: conventional, conservative"),
            std::string::npos)
      << r.output;
  r = run("explore --approach conservative --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("ssc.model: approach 'conservative' with gain set 'conventional' needs "
                          "a scene-completion model"),
            std::string::npos)
      << r.output;
  r = run("explore --gain curious --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--gain: got 'curious', allowed: conventional, ssc"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, ExploreWritesTheRecord) {
  test::TempDir tmp;
  const auto out = tmp.path() / "ep";
  const auto r = run("explore --preset apartment --duration 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("real-time factor"), std::string::npos) << "a progress line";
  for (const char* f : {"config.yaml", "summary.json", "metrics.csv", "trajectory.csv",
                        "collisions.csv", "timing.json", "measured_map.fsmap",
                        "measured_surface.ply", "snapshot_scene.png", "snapshot_measured.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  EXPECT_NE(readFile(out / "summary.json").find("\"outcome\": \"completed\""), std::string::npos);
  const std::string summary = readFile(out / "summary.json");

  // A second run into the same folder is refused before it simulates, the record intact.
  auto again = run("explore --preset apartment --duration 3 --seed 2 --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("--out: " + out.string() + " already holds a record (summary.json); "
                              "pass --force"),
            std::string::npos) << again.output;
  EXPECT_EQ(readFile(out / "summary.json"), summary);
  // With --force the old run's files go, even those the new run does not write (no predictor
  // here: an old predicted map would have stayed); files that are not the record's stay.
  writeFileAtomic(out / "predicted_map.ply", "old");
  writeFileAtomic(out / "snapshot_predicted.png", "old");
  writeFileAtomic(out / "notes.txt", "mine");
  again = run("explore --preset apartment --duration 3 --seed 2 --force --out " + out.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_FALSE(std::filesystem::exists(out / "predicted_map.ply"));
  EXPECT_FALSE(std::filesystem::exists(out / "snapshot_predicted.png"));
  EXPECT_EQ(readFile(out / "notes.txt"), "mine");
  EXPECT_NE(readFile(out / "summary.json"), summary);
  std::set<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(out)) files.insert(e.path().filename());
  const std::set<std::string> expected = {
      "notes.txt", "config.yaml", "summary.json", "metrics.csv", "trajectory.csv",
      "collisions.csv", "decisions.csv", "timing.json", "measured_map.fsmap",
      "measured_surface.ply", "snapshot_explorable.png", "snapshot_scene.png",
      "snapshot_measured.png", "replay_voxels.bin"};
  EXPECT_EQ(files, expected);

  // --no-maps (a study's record_maps: false): the same record but the final maps and the
  // replay's voxels, ~250 MB an episode on large_flat; a replay of it says why there is none.
  const auto lean = tmp.path() / "lean";
  again = run("explore --preset apartment --duration 3 --seed 2 --no-maps --out " + lean.string());
  ASSERT_EQ(again.code, 0) << again.output;
  std::set<std::string> lean_files;
  for (const auto& e : std::filesystem::directory_iterator(lean)) lean_files.insert(e.path().filename());
  std::set<std::string> expected_lean = expected;
  for (const char* f : {"notes.txt", "measured_map.fsmap", "measured_surface.ply", "replay_voxels.bin"}) {
    expected_lean.erase(f);
  }
  EXPECT_EQ(lean_files, expected_lean);
  EXPECT_EQ(readFile(lean / "summary.json"), readFile(out / "summary.json")) << "the same episode";
  EXPECT_EQ(readFile(lean / "metrics.csv"), readFile(out / "metrics.csv"));
  again = run("view " + lean.string());
  EXPECT_NE(again.code, 0);
  EXPECT_NE(again.output.find("replay_voxels.bin: missing (records written with explore --no-maps"),
            std::string::npos) << again.output;
  again = run("explore --preset apartment --duration 3 --no-maps --view --out " +
              (tmp.path() / "both").string());
  EXPECT_NE(again.code, 0) << "a replay needs the voxels --no-maps leaves out";
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "both" / "summary.json"));

  // An --out that cannot be written is found before 900 simulated seconds, not after.
  const auto blocked = out / "notes.txt" / "ep";
  again = run("explore --preset apartment --duration 900 --out " + blocked.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("--out: " + blocked.string() + " cannot take the record"),
            std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("real-time factor"), std::string::npos) << "it must not simulate";
}

TEST(Cli, RenderWritesFrameAndSnapshots) {
  test::TempDir tmp;
  const auto r = run("render --config " + (test::sourceDir() / "config/default.yaml").string() +
                     " --preset apartment --out " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"config.yaml", "frame_color.png", "frame_depth.png", "frame_depth_mm.png",
                        "frame_labels.png", "snapshot_camera.png", "snapshot_top_down.png"}) {
    EXPECT_GT(std::filesystem::file_size(tmp.path() / f), 100u) << f;
  }
}

TEST(Cli, MapBuildWritesTheMapAndMapInfoRejectsACorruptFile) {
  test::TempDir tmp;
  Result r = run("map build --preset apartment --frames 3 --out " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"config.yaml", "measured_map.fsmap", "measured_surface.ply", "map_metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(tmp.path() / f)) << f;
  }
  // A scene without rooms (an imported mesh) is refused before anything is written.
  std::ofstream(tmp.path() / "box.obj") << "o crate\nv 0 0 0\nv 4 0 0\nv 0 4 0\nv 0 0 3\n"
                                           "f 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  std::ofstream(tmp.path() / "box.json") << R"({"objects": {"crate": "objects"}})";
  r = run("scene import " + (tmp.path() / "box.obj").string() + " --labels " +
          (tmp.path() / "box.json").string() + " --start 3.5 3.5 2.5 --out " + (tmp.path() / "box").string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = run("map build --scene " + (tmp.path() / "box").string() + " --frames 3 --out " +
          (tmp.path() / "box_map").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("box: has no rooms, and map build loops the camera"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "box_map"));

  const auto map = tmp.path() / "measured_map.fsmap";
  r = run("map info " + map.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("checksum ok"), std::string::npos);
  const std::string bytes = readFile(map);
  writeFileAtomic(map, bytes.substr(0, bytes.size() / 2));
  r = run("map info " + map.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(map.string()), std::string::npos) << r.output;
}

}  // namespace
}  // namespace foresight
