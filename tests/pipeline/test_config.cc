#include <gtest/gtest.h>

#include <fstream>

#include "foresight/pipeline/config.h"
#include "foresight/pipeline/ssc_setup.h"
#include "test_paths.h"

namespace foresight {
namespace {

std::string errorOf(const std::string& yaml) {
  return test::invalidArgumentMessage([&] { parseConfig(yaml, "cfg.yaml"); });
}

TEST(Config, DefaultFileParsesToTheBuiltInDefaults) {
  const ForesightConfig c = loadConfig(test::sourceDir() / "config/default.yaml");
  const ForesightConfig d;
  EXPECT_EQ(configToYaml(c), configToYaml(d));
  EXPECT_EQ(c.camera.intrinsics.width, 640);
  EXPECT_NEAR(c.camera.intrinsics.fx, 320.0, 1e-9);
  EXPECT_TRUE(c.camera.T_B_C.isApprox(defaultCameraMount(), 1e-12));
}

TEST(Config, EffectiveYamlRoundTrips) {
  ForesightConfig c;
  c.seed = 99;
  c.scene.generator.preset = HousePreset::kOffice;
  c.scene.generator.size_scale = 1.3;
  c.camera.noise.enabled = false;
  c.camera.intrinsics = CameraIntrinsics::fromHorizontalFov(320, 240, 1.2);
  c.camera.T_B_C.translation() = Vec3d(0.2, 0.0, -0.05);
  const std::string yaml = configToYaml(c);
  const ForesightConfig back = parseConfig(yaml, "roundtrip");
  EXPECT_EQ(configToYaml(back), yaml);
  EXPECT_EQ(back.seed, 99u);
  EXPECT_NEAR(back.camera.intrinsics.fx, c.camera.intrinsics.fx, 1e-9);
}

TEST(Config, ARecordLackingAKeyReadsTheValueTheKeyWasIntroducedAtNotTodaysDefault) {
  // Before, a record written before planner.turns_before_route existed (the headline's, with
  // a full turn: 4) read back as today's default (1 since session 21), and every such record
  // stopped matching its study file, which pins the 4 it ran with.
  const ForesightConfig today;
  ASSERT_EQ(today.planner.turns_before_route, 1);
  std::string yaml = configToYaml(today);
  const size_t at = yaml.find("  turns_before_route: 1\n");
  ASSERT_NE(at, std::string::npos) << yaml;
  yaml.erase(at, std::string("  turns_before_route: 1\n").size());
  EXPECT_EQ(parseRecordedConfig(yaml, "config.yaml").planner.turns_before_route, 4);
  EXPECT_EQ(parseConfig(yaml, "episode.yaml").planner.turns_before_route, 1)
      << "an input config takes today's default";
  // A record that names the key keeps its value, and reads otherwise as parseConfig does.
  EXPECT_EQ(configToYaml(parseRecordedConfig(configToYaml(today), "config.yaml")),
            configToYaml(today));
  EXPECT_EQ(parseRecordedConfig("planner: {turns_before_route: 2}\n", "r").planner.turns_before_route, 2);
  EXPECT_EQ(parseRecordedConfig("seed: 3\n", "r").planner.turns_before_route, 4)
      << "a record without the section";
  // A nested key: planner.frontier_route.validate_legs, false until session 22 (true since).
  ASSERT_TRUE(today.planner.frontier_route.validate_legs);
  std::string older = configToYaml(today);
  const std::string legs_line = "    validate_legs: true\n";
  const size_t legs_at = older.find(legs_line);
  ASSERT_NE(legs_at, std::string::npos) << older;
  older.erase(legs_at, legs_line.size());
  EXPECT_FALSE(parseRecordedConfig(older, "config.yaml").planner.frontier_route.validate_legs);
  EXPECT_TRUE(parseConfig(older, "episode.yaml").planner.frontier_route.validate_legs);
  EXPECT_FALSE(parseRecordedConfig("seed: 3\n", "r").planner.frontier_route.validate_legs);
  // The stop rule of session 23 (route_shift.yaml): a record without its keys flew without a
  // crumb, without a crumb near the route's goal and with cells at their centres.
  ASSERT_EQ(today.planner.crumb_value, 25.0);
  ASSERT_EQ(today.planner.crumb_near_goal_m, 3.0);
  ASSERT_TRUE(today.planner.frontier_route.shift_cells);
  std::string before23 = configToYaml(today);
  for (const std::string line : {"  crumb_value: 25\n", "  crumb_near_goal_m: 3\n", "    shift_cells: true\n"}) {
    const size_t k = before23.find(line);
    ASSERT_NE(k, std::string::npos) << line << before23;
    before23.erase(k, line.size());
  }
  const ForesightConfig old23 = parseRecordedConfig(before23, "config.yaml");
  EXPECT_EQ(old23.planner.crumb_value, -1.0);
  EXPECT_EQ(old23.planner.crumb_near_goal_m, 0.0);
  EXPECT_FALSE(old23.planner.frontier_route.shift_cells);
  const ForesightConfig input23 = parseConfig(before23, "episode.yaml");
  EXPECT_EQ(input23.planner.crumb_value, 25.0);
  EXPECT_TRUE(input23.planner.frontier_route.shift_cells);
  const std::string e = test::invalidArgumentMessage(
      [] { parseRecordedConfig("planner: 3\n", "rec/config.yaml"); });
  EXPECT_NE(e.find("rec/config.yaml"), std::string::npos) << e;
}

TEST(Config, UnknownKeysAreErrorsNamingFileAndField) {
  EXPECT_EQ(errorOf("camera:\n  widht: 320\n"),
            "cfg.yaml: camera.widht: unknown key; allowed here: width, height, hfov_deg, rate_hz, "
            "max_depth_m, num_threads, mount_position_m, mount_rpy_deg, noise");
  EXPECT_NE(errorOf("bogus: 1\n").find("cfg.yaml: bogus: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("camera:\n  noise:\n    sigma: 1\n").find("camera.noise.sigma"),
            std::string::npos);
}

TEST(Config, WrongTypesAndRangesAreNamed) {
  EXPECT_EQ(errorOf("camera:\n  width: wide\n"),
            "cfg.yaml: camera.width: expected an integer, got 'wide'");
  EXPECT_EQ(errorOf("seed: -3\n"), "cfg.yaml: seed: expected a non-negative integer, got '-3'");
  const std::string range = errorOf("scene:\n  door_width_m: 0.5\n");
  EXPECT_NE(range.find("cfg.yaml: scene.door_width_m: got 0.5, allowed [0.8, 1.4]"),
            std::string::npos)
      << range;
  EXPECT_NE(errorOf("scene:\n  preset: castle\n").find("allowed: apartment, house, office"),
            std::string::npos);
  EXPECT_NE(errorOf("camera:\n  mount_position_m: [1, 2]\n").find("a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf("camera:\n  mount_position_m: [0.3, 0, 1e308]\n")
                .find("cfg.yaml: camera.mount_position_m[2]: got 1e+308, allowed [-1, 1]"),
            std::string::npos)
      << errorOf("camera:\n  mount_position_m: [0.3, 0, 1e308]\n");
  EXPECT_NE(errorOf("camera:\n  rate_hz: .nan\n").find("camera.rate_hz"), std::string::npos);
  EXPECT_NE(errorOf("camera: [1, 2]\n").find("camera: expected a mapping"), std::string::npos);
  EXPECT_NE(errorOf("camera:\n  width: [\n").find("cfg.yaml: not valid YAML"), std::string::npos);
}

TEST(Config, VehicleParametersAreReadAndCheckedByName) {
  const ForesightConfig c = parseConfig(
      "simulator:\n  collision_policy: continue\n  vehicle:\n    mass_kg: 2.0\n", "cfg.yaml");
  EXPECT_EQ(c.simulator.collision_policy, CollisionPolicy::kContinue);
  EXPECT_EQ(c.simulator.vehicle.mass_kg, 2.0);
  EXPECT_NE(errorOf("simulator:\n  vehicle:\n    mass_kg: 0\n")
                .find("cfg.yaml: simulator.vehicle.mass_kg: got 0, must be finite and > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("simulator:\n  vehicle:\n    motor_time_constant_down_s: -1\n")
                .find("simulator.vehicle.motor_time_constant_down_s"),
            std::string::npos);
  EXPECT_NE(errorOf("simulator:\n  vehicle:\n    mass_kg: 4.0\n").find("thrust-to-weight"),
            std::string::npos);
  EXPECT_NE(errorOf("simulator:\n  collision_policy: bounce\n").find("allowed: stop, continue"),
            std::string::npos);
}

TEST(Config, SceneCompletionSectionIsReadAndChecked) {
  const ForesightConfig d;
  EXPECT_EQ(d.ssc.network.model, "none");
  const ForesightConfig c = parseConfig(
      "ssc:\n  model: palnet\n  weights: /w/palnet.pt\n  rate_hz: 2\n  placement:\n"
      "    forward_offset_m: 0.5\n  encoder:\n    margin_m: 0.04\n",
      "cfg.yaml");
  EXPECT_EQ(c.ssc.network.model, "palnet");
  EXPECT_EQ(c.ssc.rate_hz, 2.0);
  EXPECT_EQ(c.ssc.predictor.placement.forward_offset_m, 0.5);
  EXPECT_EQ(c.ssc.predictor.encoder.margin_m, 0.04);
  EXPECT_EQ(configToYaml(parseConfig(configToYaml(c), "back")), configToYaml(c));
  EXPECT_NE(errorOf("ssc:\n  model: sscnet\n").find(
                "cfg.yaml: ssc.model: 'sscnet' is not a model; allowed: none, palnet"),
            std::string::npos)
      << errorOf("ssc:\n  model: sscnet\n");
  EXPECT_NE(errorOf("ssc:\n  model: palnet\n").find("cfg.yaml: ssc.weights: a weight file is required"),
            std::string::npos);
  EXPECT_NE(errorOf("ssc:\n  encoder:\n    sample_offset: 2\n").find("ssc.encoder.sample_offset"),
            std::string::npos);
  EXPECT_NE(errorOf("ssc:\n  placement:\n    floor_voxels_below: -1\n")
                .find("ssc.placement.floor_voxels_below"),
            std::string::npos);
}

TEST(Config, RelativeWeightsAndSceneFilesAreFoundNextToTheConfigFile) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "exp");
  std::ofstream(dir.path() / "exp" / "c.yaml")
      << "ssc:\n  model: palnet\n  weights: ../models/w.pt\nscene:\n  file: homes/a/scene.yaml\n";
  const ForesightConfig c = loadConfig(dir.path() / "exp" / "c.yaml");
  EXPECT_EQ(c.ssc.network.weights, (dir.path() / "models" / "w.pt").string());
  // Once resolved against the working folder, unlike the weights beside it.
  EXPECT_EQ(c.scene.file, (dir.path() / "exp" / "homes" / "a" / "scene.yaml").string());
}

TEST(Config, WithoutAModelNoNetworkIsEverLoaded) {
  ForesightConfig c;
  c.ssc.network.weights = "/nonexistent/weights.pt";  // would fail if anything read it
  EXPECT_EQ(makeSscPredictor(c), nullptr);
  c.ssc.network.model = "palnet";
  const std::string e = test::invalidArgumentMessage([&] { makeSscPredictor(c); });
  EXPECT_NE(e.find("/nonexistent/weights.pt: cannot open the weight file"), std::string::npos) << e;
}

TEST(Config, EveryApproachPresetLoadsWithItsApproachAndGainSet) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "config/approaches")) {
    const ForesightConfig c = loadConfig(e.path());
    const std::string stem = e.path().stem().string();
    const bool ssc_gain = stem.size() > 9 && stem.substr(stem.size() - 9) == "_ssc_gain";
    EXPECT_EQ(c.approach, ssc_gain ? stem.substr(0, stem.size() - 9) : stem) << stem;
    EXPECT_EQ(c.planner.gain.set, ssc_gain ? GainSet::kSsc : GainSet::kConventional) << stem;
    ++files;
  }
  EXPECT_EQ(files, 12) << "six approaches, with and without the SSC gain";
  EXPECT_NE(errorOf("approach: conservative\n").find("ssc.model: approach 'conservative'"),
            std::string::npos)
      << errorOf("approach: conservative\n");
  EXPECT_NE(errorOf("approach: reckless\n").find("approach: got 'reckless', allowed: conventional"),
            std::string::npos);
}

TEST(Config, MissingFileIsAnError) {
  try {
    loadConfig("/nonexistent/foresight.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/foresight.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace foresight
