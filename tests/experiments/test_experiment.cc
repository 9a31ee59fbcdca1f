// Experiment files: their checks (each error names the file and the key path) and their
// expansion into the cross product of episodes; every shipped experiment file loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <string>

#include "foresight/common/atomic_file.h"
#include "foresight/experiments/experiment.h"
#include "foresight/experiments/sweep.h"
#include "foresight/pipeline/config.h"
#include "test_paths.h"

namespace foresight {
namespace {

TEST(Experiment, FilesAreCheckedAndExpandToTheCrossProduct) {
  test::TempDir tmp;
  auto error = [&](const std::string& yaml) {
    writeFileAtomic(tmp.path() / "e.yaml", yaml);
    try {
      loadExperiment(tmp.path() / "e.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string ok =
      "approaches: [conventional, optimistic]\ngain_sets: [conventional, ssc]\n"
      "config:\n  ssc: {model: unet2d, weights: w.pt}\n"
      "scenes:\n  - {preset: apartment, seed: 4}\n  - {preset: house, seed: 5, size_scale: 0.9}\n"
      "seeds: [1, 2, 3]\nduration_s: 30\n";
  writeFileAtomic(tmp.path() / "e.yaml", ok);
  const ExperimentSpec spec = loadExperiment(tmp.path() / "e.yaml");
  const auto eps = expandExperiment(spec);
  ASSERT_EQ(eps.size(), 2u * 2u * 2u * 3u);
  EXPECT_EQ(eps[0].id, "conventional-conventional-apartment_4-s1");
  EXPECT_EQ(eps.back().id, "optimistic-ssc-house_5_x0.90-s3");
  EXPECT_EQ(eps.back().config.approach, "optimistic");
  EXPECT_EQ(eps.back().config.scene.seed, 5u);
  EXPECT_EQ(eps.back().config.seed, 3u);
  EXPECT_EQ(eps.back().config.episode.duration_s, 30.0);
  // Weights relative to the experiment file.
  EXPECT_EQ(eps[0].config.ssc.network.weights, (tmp.path() / "w.pt").lexically_normal().string());

  EXPECT_NE(error(ok + "bogus: 1\n").find("e.yaml: bogus: unknown key"), std::string::npos);
  // record_maps (default true) runs each episode with or without --no-maps, and is no part of
  // an episode's config: a study that turns it off mid-run keeps its records.
  EXPECT_TRUE(spec.record_maps);
  const auto dir = tmp.path() / "episodes" / eps[0].id;
  const std::vector<std::string> with_maps = {"/bin/foresight", "explore", "--config",
                                              (dir / "episode.yaml").string(), "--out", dir.string()};
  EXPECT_EQ(episodeCommand("/bin/foresight", dir, spec.record_maps), with_maps);
  writeFileAtomic(tmp.path() / "e.yaml", ok + "record_maps: false\n");
  const ExperimentSpec lean = loadExperiment(tmp.path() / "e.yaml");
  EXPECT_FALSE(lean.record_maps);
  std::vector<std::string> without = with_maps;
  without.push_back("--no-maps");
  EXPECT_EQ(episodeCommand("/bin/foresight", dir, lean.record_maps), without);
  const auto lean_eps = expandExperiment(lean);
  ASSERT_EQ(lean_eps.size(), eps.size());
  for (size_t i = 0; i < eps.size(); ++i) {
    EXPECT_EQ(configToYaml(lean_eps[i].config), configToYaml(eps[i].config)) << eps[i].id;
  }
  EXPECT_NE(error(ok + "record_maps: sometimes\n").find("e.yaml: record_maps"), std::string::npos)
      << error(ok + "record_maps: sometimes\n");
  // Episodes that would share a record folder (the sweep reported both done, report counted one
  // record twice): a repeated seed, and scales equal to two decimals.
  const std::string scenes = "approaches: [conventional]\ngain_sets: [conventional]\nduration_s: 30\n";
  EXPECT_NE(error(scenes + "scenes: [{preset: house, seed: 2}]\nseeds: [1, 1]\n")
                .find("two episodes would share the record folder 'conventional-conventional-house_2-s1'"),
            std::string::npos);
  EXPECT_NE(error(scenes + "scenes: [{preset: house, seed: 2, size_scale: 1.101},"
                           " {preset: house, seed: 2, size_scale: 1.104}]\nseeds: [1]\n")
                .find("house_2_x1.10-s1"),
            std::string::npos);
  // A variant name becomes a folder name and a plot label: a line break or a path is refused.
  for (const std::string bad : {"\"a\\nsystem('x')\"", "\"../up\"", "\"..\"", "\"a b\""}) {
    EXPECT_NE(error(scenes + "scenes: [{preset: house}]\nseeds: [1]\nvariants:\n  - {name: " + bad + "}\n")
                  .find("variants[0].name: got '"),
              std::string::npos) << bad;
  }
  // Explicit groups instead of the cross product.
  writeFileAtomic(tmp.path() / "g.yaml",
                  "groups:\n  - {approach: conventional, gain_set: conventional}\n"
                  "  - {approach: conservative, gain_set: ssc}\n"
                  "config:\n  ssc: {model: unet2d, weights: w.pt}\n"
                  "scenes: [{preset: house, seed: 2}]\nseeds: [7]\n");
  const auto grouped = expandExperiment(loadExperiment(tmp.path() / "g.yaml"));
  ASSERT_EQ(grouped.size(), 2u);
  EXPECT_EQ(grouped[1].id, "conservative-ssc-house_2-s7");
  EXPECT_NE(error("groups: [{approach: conventional, gain_set: conventional}]\n"
                  "approaches: [conventional]\nscenes: [{preset: house}]\nseeds: [1]\n")
                .find("not both"),
            std::string::npos);
  EXPECT_NE(error("approaches: [sideways]\ngain_sets: [ssc]\nscenes: [{preset: house}]\nseeds: [1]\n")
                .find("sideways"),
            std::string::npos);
  EXPECT_NE(error("approaches: [conventional]\ngain_sets: [ssc]\nscenes: [{preset: castle}]\nseeds: [1]\n")
                .find("scenes[0].preset"),
            std::string::npos);
  EXPECT_NE(error("approaches: [conventional]\ngain_sets: [conventional]\nscenes: []\nseeds: [1]\n")
                .find("scenes"),
            std::string::npos);
  // An episode config that does not validate is refused at load time, naming the episode.
  EXPECT_NE(error("approaches: [optimistic]\ngain_sets: [conventional]\n"
                  "scenes: [{preset: house}]\nseeds: [1]\n")
                .find("episode optimistic-conventional-house_1-s1"),
            std::string::npos);
}

TEST(Experiment, TheShippedExperimentFilesLoadAndNameExistingWeights) {
  const auto files = test::yamlFilesIn(test::sourceDir() / "config" / "experiments");
  // Weights under ../shared (the thesis's PALNet) exist only next to a clone made for this
  // project: checked there, and always in CI (FORESIGHT_REQUIRE_SHARED).
  const std::string shared =
      (test::sourceDir().parent_path() / "shared").lexically_normal().string() + "/";
  const bool have_shared = !test::sharedDir().empty() || test::sharedRequired();
  int shared_weights = 0;
  for (const auto& file : files) {
    const ExperimentSpec spec = loadExperiment(file);
    const auto episodes = expandExperiment(spec);
    EXPECT_FALSE(episodes.empty()) << file;
    for (const auto& ep : episodes) {
      if (!ep.config.ssc.network.enabled()) continue;
      const std::string& w = ep.config.ssc.network.weights;
      if (w.rfind(shared, 0) == 0) {
        ++shared_weights;
        if (!have_shared) continue;
      }
      EXPECT_TRUE(std::filesystem::exists(w)) << file << ": " << w;
    }
  }
  EXPECT_GE(files.size(), 4u);
  EXPECT_GT(shared_weights, 0) << "the PALNet ablation names ../shared/models/palnet_nyu.pt";
}

TEST(Experiment, TheHeadlineStudyFamilyKeepsItsNetworkAndTheAblationsDeclareTheOthers) {
  const auto dir = test::sourceDir() / "config" / "experiments";
  const auto v1 = (test::sourceDir() / "models" / "unet2d.pt").lexically_normal().string();
  const auto v2 = (test::sourceDir() / "models" / "unet2d_v2.pt").lexically_normal().string();
  // Every episode of a study runs one network: the headline (restarted in session 14 with the
  // retrained unet2d_v2.pt) and its second regime name it, whatever the presets ship later.
  for (const char* name : {"headline.yaml", "headline_sc_explorer.yaml", "headline_sc_explorer_v2.yaml"}) {
    for (const auto& ep : expandExperiment(loadExperiment(dir / name))) {
      EXPECT_EQ(ep.config.ssc.network.model, "unet2d") << name << " " << ep.id;
      EXPECT_EQ(ep.config.ssc.network.weights, v2) << name << " " << ep.id;
    }
  }
  const auto ablations = expandExperiment(loadExperiment(dir / "headline_ablations.yaml"));
  ASSERT_EQ(ablations.size(), 3u * 5u * 3u * 2u);
  std::map<std::string, int> by_network;
  for (const auto& ep : ablations) {
    const auto& n = ep.config.ssc.network;
    if (ep.variant == "unet2d_v1_1hz") {
      EXPECT_EQ(n.weights, v1) << ep.id;
    } else if (ep.variant == "palnet_1hz") {
      EXPECT_EQ(n.model, "palnet") << ep.id;
    } else {
      // The gain variant changes the unknown weight and nothing else of the scx gain.
      EXPECT_EQ(ep.config.planner.gain.scx.unknown_weight, ep.variant == "scx_unknown_1" ? 1.0 : 0.0)
          << ep.id;
      EXPECT_EQ(n.weights, v2) << ep.id;
    }
    ++by_network[ep.variant];
  }
  EXPECT_EQ(by_network.size(), 5u);
  for (const auto& [variant, count] : by_network) EXPECT_EQ(count, 18) << variant;
}

TEST(Experiment, TheScExplorerHeadlineV2FliesTheChangedRegimeOnTheReportedScenesInPairs) {
  // 4 groups x 3 reported scenes x 10 seeds, paired by scene and seed, with what
  // sc_explorer_map_fix_stop25's rule put into the regime pinned in the file.
  const auto spec = loadExperiment(test::sourceDir() / "config/experiments/headline_sc_explorer_v2.yaml");
  const auto eps = expandExperiment(spec);
  ASSERT_EQ(eps.size(), 4u * 3u * 10u);
  std::map<std::pair<uint64_t, uint64_t>, int> pairs;
  for (const auto& ep : eps) {
    EXPECT_GE(ep.config.scene.seed, 1u) << ep.id;
    EXPECT_LE(ep.config.scene.seed, 3u) << ep.id;
    EXPECT_EQ(ep.config.scene.generator.preset, HousePreset::kLargeFlat) << ep.id;
    EXPECT_EQ(ep.config.scene.generator.door_width_m, 1.2) << ep.id;
    EXPECT_EQ(ep.config.simulator.vehicle.collision_radius_m, 0.35) << ep.id;
    EXPECT_EQ(ep.config.planner.limits.max_speed_m_s, 1.0) << ep.id;
    EXPECT_EQ(ep.config.planner.traversability.start_tolerance_m, 0.08) << ep.id;
    EXPECT_TRUE(ep.config.mapping.hit_occupancy) << ep.id;
    EXPECT_EQ(ep.config.planner.min_value, 25.0) << ep.id;
    EXPECT_EQ(ep.config.planner.crumb_value, -1.0) << ep.id;
    EXPECT_EQ(ep.config.episode.duration_s, 900.0) << ep.id;
    ++pairs[{ep.config.scene.seed, ep.config.seed}];
  }
  EXPECT_EQ(pairs.size(), 30u);
  for (const auto& [key, n] : pairs) EXPECT_EQ(n, 4) << key.first << " " << key.second;
  ASSERT_TRUE(spec.comparison.declared());
  EXPECT_EQ(spec.comparison.baselineGroup(), "conventional+conventional");
  EXPECT_EQ(spec.comparison.times_s, (std::vector<double>{150, 300, 600, 900}));
  EXPECT_FALSE(spec.record_maps);
}

// A tuning file's 12 episodes: the conventional planner on the calibration scenes only (science
// rule: nothing is tuned on the scenes a study reports, large_flat 1-3).
std::vector<SweepEpisode> calibrationTuning(const std::string& file, size_t episodes = 4 * 3) {
  const auto eps = expandExperiment(loadExperiment(test::sourceDir() / "config/experiments" / file));
  EXPECT_EQ(eps.size(), episodes) << file;
  for (const auto& ep : eps) {
    EXPECT_GE(ep.config.scene.seed, 101u) << ep.id;
    EXPECT_EQ(ep.config.scene.generator.preset, HousePreset::kLargeFlat) << ep.id;
    EXPECT_EQ(ep.config.approach, "conventional") << ep.id;
  }
  return eps;
}

TEST(Experiment, TheStopValueTuningRunsOnTheCalibrationScenesOnly) {
  const auto eps = calibrationTuning("stall_tuning.yaml");
  std::set<double> stops;
  for (const auto& ep : eps) {
    EXPECT_EQ(ep.variant, "stop_" + std::to_string(int(ep.config.planner.min_value))) << ep.id;
    stops.insert(ep.config.planner.min_value);
  }
  EXPECT_EQ(stops, (std::set<double>{1.0, 25.0, 100.0, 400.0}));
}

TEST(Experiment, TheTurnTuningRunsOnTheCalibrationScenesOnlyAtTheStopValueItTunesFrom) {
  const auto eps = calibrationTuning("turn_tuning.yaml");
  std::set<int> turns;
  for (const auto& ep : eps) {
    EXPECT_EQ(ep.config.planner.min_value, 25.0) << ep.id;
    EXPECT_EQ(ep.variant, "turns_" + std::to_string(ep.config.planner.turns_before_route)) << ep.id;
    turns.insert(ep.config.planner.turns_before_route);
  }
  EXPECT_EQ(turns, (std::set<int>{0, 1, 2, 4}));
  // turns_4 repeats stall_tuning's stop_25 runs: the same configuration.
  const auto stall = expandExperiment(
      loadExperiment(test::sourceDir() / "config/experiments/stall_tuning.yaml"));
  for (const auto& ep : eps) {
    if (ep.variant != "turns_4") continue;
    const auto same = std::find_if(stall.begin(), stall.end(), [&](const auto& s) {
      return s.variant == "stop_25" && s.config.scene.seed == ep.config.scene.seed;
    });
    ASSERT_NE(same, stall.end()) << ep.id;
    EXPECT_EQ(configToYaml(same->config), configToYaml(ep.config)) << ep.id;
  }
}

// The run of `variant` in `in` on the same scene and seed as `like`.
std::vector<SweepEpisode>::const_iterator sameSceneAndSeed(const std::vector<SweepEpisode>& in,
                                                           const std::string& variant,
                                                           const SweepEpisode& like) {
  return std::find_if(in.begin(), in.end(), [&](const SweepEpisode& t) {
    return t.variant == variant && t.seed == like.seed &&
           t.config.scene.seed == like.config.scene.seed;
  });
}

// `ep` (abandon_after_drops 1) is `base` but for that key.
void expectSameButAbandon(const SweepEpisode& ep, const SweepEpisode& base) {
  ForesightConfig undone = ep.config;
  EXPECT_EQ(undone.planner.frontier_route.abandon_after_drops, 1) << ep.id;
  undone.planner.frontier_route.abandon_after_drops = 0;
  EXPECT_EQ(configToYaml(undone), configToYaml(base.config)) << ep.id;
}

TEST(Experiment, TheTurnFollowUpRunsOnTheCalibrationScenesRepeatsTheTurnTuningsSeedAndPairsItsAbandonVariant) {
  const auto eps = calibrationTuning("turn_followup.yaml", 4 * 3 * 3);
  const auto tuning = expandExperiment(
      loadExperiment(test::sourceDir() / "config/experiments/turn_tuning.yaml"));
  int repeated = 0, abandon = 0;
  for (const auto& ep : eps) {
    EXPECT_EQ(ep.config.planner.min_value, 25.0) << ep.id;
    if (ep.variant == "turns_4_abandon_1") {
      // turns_4's run on the same scene and seed but for the declared key.
      const auto base = sameSceneAndSeed(eps, "turns_4", ep);
      ASSERT_NE(base, eps.end()) << ep.id;
      expectSameButAbandon(ep, *base);
      ++abandon;
      continue;
    }
    EXPECT_EQ(ep.config.planner.frontier_route.abandon_after_drops, 0) << ep.id;
    EXPECT_EQ(ep.variant, "turns_" + std::to_string(ep.config.planner.turns_before_route)) << ep.id;
    if (ep.seed != 1) continue;
    const auto same = std::find_if(tuning.begin(), tuning.end(), [&](const auto& t) {
      return t.variant == ep.variant && t.seed == 1 && t.config.scene.seed == ep.config.scene.seed;
    });
    ASSERT_NE(same, tuning.end()) << ep.id;
    EXPECT_EQ(configToYaml(same->config), configToYaml(ep.config)) << ep.id;
    ++repeated;
  }
  EXPECT_EQ(repeated, 9);
  EXPECT_EQ(abandon, 9);
}

TEST(Experiment, TheTurnAbandonCheckRepeatsTheTurnFollowUpsRunsButForThePairItChecks) {
  // Its turns_1 and turns_4 runs are turn_followup's (copied records stay valid), and
  // turns_1_abandon_1 is turns_1 but for the one key.
  const auto eps = calibrationTuning("turn_abandon_check.yaml", 3 * 3 * 3);
  const auto followup = expandExperiment(
      loadExperiment(test::sourceDir() / "config/experiments/turn_followup.yaml"));
  int repeated = 0, checked = 0;
  for (const auto& ep : eps) {
    if (ep.variant == "turns_1_abandon_1") {
      const auto base = sameSceneAndSeed(eps, "turns_1", ep);
      ASSERT_NE(base, eps.end()) << ep.id;
      expectSameButAbandon(ep, *base);
      ++checked;
      continue;
    }
    const auto same = sameSceneAndSeed(followup, ep.variant, ep);
    ASSERT_NE(same, followup.end()) << ep.id;
    EXPECT_EQ(same->id, ep.id) << "the same record folder";
    EXPECT_EQ(configToYaml(same->config), configToYaml(ep.config)) << ep.id;
    ++repeated;
  }
  EXPECT_EQ(repeated, 18);
  EXPECT_EQ(checked, 9);
}

// A calibration check whose variants in `earlier` repeat an earlier study's runs (variant -> the
// study file whose records it reuses: same record folders and configs), and whose other
// variants are one of the checked file's own but for what they check: `undo` restores that
// and names the variant the episode must then equal. Returns the episodes undone.
int expectRepeatsButFor(
    const std::string& file, size_t episodes, const std::map<std::string, std::string>& earlier,
    const std::function<std::string(const SweepEpisode&, ForesightConfig*)>& undo) {
  const auto eps = calibrationTuning(file, episodes);
  const auto dir = test::sourceDir() / "config/experiments";
  std::map<std::string, std::vector<SweepEpisode>> earlier_eps;
  for (const auto& [variant, study] : earlier) {
    earlier_eps[variant] = expandExperiment(loadExperiment(dir / study));
  }
  size_t repeated = 0;
  int undone_count = 0;
  for (const auto& ep : eps) {
    const auto it = earlier_eps.find(ep.variant);
    const bool repeats = it != earlier_eps.end();
    ForesightConfig undone = ep.config;
    const auto& in = repeats ? it->second : eps;
    const auto same = sameSceneAndSeed(in, repeats ? ep.variant : undo(ep, &undone), ep);
    EXPECT_NE(same, in.end()) << file << ": " << ep.id;
    if (same == in.end()) continue;
    if (repeats) EXPECT_EQ(same->id, ep.id) << "the same record folder";
    EXPECT_EQ(configToYaml(undone), configToYaml(same->config)) << file << ": " << ep.id;
    if (repeats) {
      ++repeated;
    } else {
      ++undone_count;
    }
  }
  EXPECT_EQ(repeated, 9 * earlier.size()) << file;
  EXPECT_FALSE(loadExperiment(dir / file).record_maps) << file;
  return undone_count;
}

TEST(Experiment, TheRetryCheckRepeatsEarlierRunsButForTheKeyItChecks) {
  // turns_1 is turn_followup's and turns_1_abandon_1 turn_abandon_check's; turns_1_abandon_1_retry
  // is turns_1_abandon_1 but for retry_abandoned.
  EXPECT_EQ(expectRepeatsButFor("retry_check.yaml", 3 * 3 * 3,
                                {{"turns_1", "turn_followup.yaml"},
                                 {"turns_1_abandon_1", "turn_abandon_check.yaml"}},
                                [](const SweepEpisode& ep, ForesightConfig* c) {
                                  EXPECT_TRUE(c->planner.frontier_route.retry_abandoned) << ep.id;
                                  c->planner.frontier_route.retry_abandoned = false;
                                  return std::string("turns_1_abandon_1");
                                }),
            9);
}

TEST(Experiment, TheLegsCheckRepeatsTheDefaultsRunsButForTheLegValidation) {
  // turns_1 is turn_followup's; turns_1_legs is turns_1 but for frontier_route.validate_legs.
  EXPECT_EQ(expectRepeatsButFor("legs_check.yaml", 2 * 3 * 3, {{"turns_1", "turn_followup.yaml"}},
                                [](const SweepEpisode& ep, ForesightConfig* c) {
                                  EXPECT_TRUE(c->planner.frontier_route.validate_legs) << ep.id;
                                  c->planner.frontier_route.validate_legs = false;
                                  return std::string("turns_1");
                                }),
            9);
}

TEST(Experiment, TheRouteSwitchWithLegsRepeatsTheLegsCheckButForTheStopAndCrumbValues) {
  // turns_1_legs is legs_check's (the default since session 22); min_300_crumb_25_legs is it but
  // for a stop value of 300 with a crumb of 25.
  EXPECT_EQ(expectRepeatsButFor("route_switch_legs.yaml", 2 * 3 * 3,
                                {{"turns_1_legs", "legs_check.yaml"}},
                                [](const SweepEpisode& ep, ForesightConfig* c) {
                                  EXPECT_EQ(c->planner.min_value, 300.0) << ep.id;
                                  EXPECT_EQ(c->planner.crumbValue(), 25.0) << ep.id;
                                  EXPECT_TRUE(c->planner.frontier_route.validate_legs) << ep.id;
                                  c->planner.min_value = 25.0;
                                  c->planner.crumb_value = -1.0;
                                  return std::string("turns_1_legs");
                                }),
            9);
}

TEST(Experiment, TheRouteGoalCrumbRepeatsTheRouteSwitchWithLegsButForTheCrumbNearTheGoal) {
  // turns_1_legs is legs_check's, min_300_crumb_25_legs route_switch_legs'; the new variant is
  // min_300_crumb_25_legs but for crumb_near_goal_m.
  EXPECT_EQ(expectRepeatsButFor("route_goal_crumb.yaml", 3 * 3 * 3,
                                {{"turns_1_legs", "legs_check.yaml"},
                                 {"min_300_crumb_25_legs", "route_switch_legs.yaml"}},
                                [](const SweepEpisode& ep, ForesightConfig* c) {
                                  EXPECT_EQ(c->planner.crumb_near_goal_m, 3.0) << ep.id;
                                  c->planner.crumb_near_goal_m = 0.0;
                                  return std::string("min_300_crumb_25_legs");
                                }),
            9);
}

// The SC-Explorer regime's checks: calibration.yaml's sc_explorer variant on the large_flat
// calibration scenes but for 1.2 m doors, the thread counts and the network (which change no
// conventional record), and what `undo` checks and sets back to the calibration's values.
void expectScExplorerCalibrationBut(
    const std::string& file,
    const std::function<void(const SweepEpisode&, const ForesightConfig& same, ForesightConfig*)>& undo) {
  const auto eps = calibrationTuning(file, 3 * 3);
  const auto calibration = expandExperiment(
      loadExperiment(test::sourceDir() / "config/experiments/calibration.yaml"));
  for (const auto& ep : eps) {
    EXPECT_EQ(ep.config.scene.generator.door_width_m, 1.2) << ep.id;
    const auto same = sameSceneAndSeed(calibration, "sc_explorer", ep);
    ASSERT_NE(same, calibration.end()) << ep.id;
    ForesightConfig c = ep.config;
    undo(ep, same->config, &c);
    c.scene.generator.door_width_m = same->config.scene.generator.door_width_m;
    c.camera.num_threads = same->config.camera.num_threads;
    c.mapping.integrator.num_threads = same->config.mapping.integrator.num_threads;
    c.ssc = same->config.ssc;
    EXPECT_EQ(configToYaml(c), configToYaml(same->config)) << ep.id;
    EXPECT_EQ(ep.config.simulator.vehicle.collision_radius_m, 0.35) << ep.id;
  }
  EXPECT_FALSE(loadExperiment(test::sourceDir() / "config/experiments" / file).record_maps);
}

// The stop rule a check pins (calibration.yaml follows today's: stop value 300 with a crumb of
// 25 within 3 m of a route's goal), checked and undone.
void expectStopRule(const SweepEpisode& ep, const ForesightConfig& same, ForesightConfig* c,
                    double min_value, double crumb, double near) {
  EXPECT_EQ(ep.config.planner.min_value, min_value) << ep.id;
  EXPECT_EQ(ep.config.planner.crumb_value, crumb) << ep.id;
  EXPECT_EQ(ep.config.planner.crumb_near_goal_m, near) << ep.id;
  c->planner.min_value = same.planner.min_value;
  c->planner.crumb_value = same.planner.crumb_value;
  c->planner.crumb_near_goal_m = same.planner.crumb_near_goal_m;
}

// The door checks: session 22's stop rule, 1.2 m doors (with `shift`, the route grid's shifted
// cells).
TEST(Experiment, TheDoorChecksAreTheCalibrationsScExplorerRegimeButForTheDoorsAndShiftedCells) {
  for (const bool shift : {false, true}) {
    expectScExplorerCalibrationBut(
        shift ? "sc_explorer_doors_shift.yaml" : "sc_explorer_doors.yaml",
        [&](const SweepEpisode& ep, const ForesightConfig& same, ForesightConfig* c) {
          expectStopRule(ep, same, c, 25.0, -1.0, 0.0);
          EXPECT_EQ(ep.config.planner.frontier_route.shift_cells, shift) << ep.id;
          c->planner.frontier_route.shift_cells = same.planner.frontier_route.shift_cells;
          // Flown before the regime had the map fixes (pinned in session 24).
          EXPECT_EQ(ep.config.planner.traversability.start_tolerance_m, 0.0) << ep.id;
          EXPECT_FALSE(ep.config.mapping.hit_occupancy) << ep.id;
          c->planner.traversability.start_tolerance_m = same.planner.traversability.start_tolerance_m;
          c->mapping.hit_occupancy = same.mapping.hit_occupancy;
        });
  }
}

// The map-fix checks: 1.2 m doors, the start tolerance and hit occupancy their rule would put
// into the regime, today's shifted route cells, and a stop rule (today's, or the door checks').
TEST(Experiment, TheMapFixChecksAreTheCalibrationsScExplorerRegimeButForDoorsToleranceAndHits) {
  for (const bool stop25 : {false, true}) {
    expectScExplorerCalibrationBut(
        stop25 ? "sc_explorer_map_fix_stop25.yaml" : "sc_explorer_map_fix.yaml",
        [&](const SweepEpisode& ep, const ForesightConfig& same, ForesightConfig* c) {
          if (stop25) {
            expectStopRule(ep, same, c, 25.0, -1.0, 0.0);
          } else {
            expectStopRule(ep, same, c, 300.0, 25.0, 3.0);
          }
          EXPECT_TRUE(ep.config.planner.frontier_route.shift_cells) << ep.id;
          EXPECT_EQ(ep.config.planner.traversability.start_tolerance_m, 0.08) << ep.id;
          EXPECT_TRUE(ep.config.mapping.hit_occupancy) << ep.id;
          c->planner.traversability.start_tolerance_m = same.planner.traversability.start_tolerance_m;
          c->mapping.hit_occupancy = same.mapping.hit_occupancy;
        });
  }
}

TEST(Experiment, TheRouteShiftRepeatsTheDefaultsRunsButForTheShiftedCells) {
  // turns_1_legs is legs_check's; turns_1_legs_shift is it but for frontier_route.shift_cells;
  // min_300_crumb_25_legs_near_3_shift is route_goal_crumb's min_300_crumb_25_legs_near_3 but
  // for the same key.
  const auto goal_crumb = expandExperiment(
      loadExperiment(test::sourceDir() / "config/experiments/route_goal_crumb.yaml"));
  EXPECT_EQ(expectRepeatsButFor("route_shift.yaml", 3 * 3 * 3,
                                {{"turns_1_legs", "legs_check.yaml"}},
                                [&](const SweepEpisode& ep, ForesightConfig* c) {
                                  EXPECT_TRUE(c->planner.frontier_route.shift_cells) << ep.id;
                                  c->planner.frontier_route.shift_cells = false;
                                  if (ep.variant == "turns_1_legs_shift") return std::string("turns_1_legs");
                                  const auto same = sameSceneAndSeed(
                                      goal_crumb, "min_300_crumb_25_legs_near_3", ep);
                                  EXPECT_NE(same, goal_crumb.end()) << ep.id;
                                  if (same != goal_crumb.end()) {
                                    EXPECT_EQ(configToYaml(*c), configToYaml(same->config)) << ep.id;
                                  }
                                  // Undone to turns_1_legs as well, to be compared with it too.
                                  c->planner.min_value = 25.0;
                                  c->planner.crumb_value = -1.0;
                                  c->planner.crumb_near_goal_m = 0.0;
                                  return std::string("turns_1_legs");
                                }),
            18);
}

TEST(Experiment, TheRouteSwitchRepeatsTheDefaultsRunsButForTheStopAndCrumbValues) {
  // turns_1 is turn_followup's (stop value 25, no crumb); each other variant is turns_1 but for
  // a higher stop value with a crumb of 25, the stop value turns_1 flies with.
  EXPECT_EQ(expectRepeatsButFor("route_switch.yaml", 3 * 3 * 3, {{"turns_1", "turn_followup.yaml"}},
                                [](const SweepEpisode& ep, ForesightConfig* c) {
                                  EXPECT_GT(c->planner.min_value, 25.0) << ep.id;
                                  EXPECT_EQ(c->planner.crumb_value, 25.0) << ep.id;
                                  EXPECT_EQ(c->planner.crumbValue(), 25.0) << ep.id;
                                  c->planner.min_value = 25.0;
                                  c->planner.crumb_value = -1.0;
                                  return std::string("turns_1");
                                }),
            18);
}

// A study read against another study's records (report --baseline-from) is a fair pair only if
// its episodes equal that study's on the same scene and seed but for what the file declares.
void expectSameButFor(const std::string& file, const std::string& group,
                      const std::function<void(ForesightConfig*)>& undo_declared) {
  const auto eps = expandExperiment(loadExperiment(test::sourceDir() / "config/experiments" / file));
  const auto ref = expandExperiment(
      loadExperiment(test::sourceDir() / "config/experiments/headline_stop25.yaml"));
  ASSERT_FALSE(eps.empty());
  for (const auto& ep : eps) {
    const auto same = std::find_if(ref.begin(), ref.end(), [&](const auto& r) {
      return r.approach == ep.approach && r.gain_set == ep.gain_set && r.seed == ep.seed &&
             r.config.scene.seed == ep.config.scene.seed;
    });
    ASSERT_NE(same, ref.end()) << ep.id;
    EXPECT_EQ(ep.approach + "+" + ep.gain_set, group) << ep.id;
    ForesightConfig c = ep.config;
    EXPECT_NE(configToYaml(c), configToYaml(same->config)) << ep.id << ": declares no change";
    undo_declared(&c);
    EXPECT_EQ(configToYaml(c), configToYaml(same->config)) << ep.id;
  }
}

TEST(Experiment, TheStopGainStudyIsHeadlineStop25sThesisGainPlannerButForItsStopRule) {
  expectSameButFor("stop_gain.yaml", "conservative+ssc", [](ForesightConfig* c) {
    EXPECT_EQ(c->planner.stop_gain, StopGain::kConventional);
    c->planner.stop_gain = StopGain::kOwn;
  });
}

TEST(Experiment, TheThesisGainAblationsAreHeadlineStop25sThesisGainPlannerButForTheirVariant) {
  expectSameButFor("thesis_gain_ablations.yaml", "conservative+ssc", [](ForesightConfig* c) {
    if (c->fusion.region == FusionRegion::kView) {
      c->fusion.region = FusionRegion::kVolume;
    } else {
      const std::filesystem::path w = c->ssc.network.weights;
      EXPECT_EQ(w.filename(), "unet2d.pt");
      c->ssc.network.weights = (w.parent_path() / "unet2d_v2.pt").string();
    }
  });
}

TEST(Experiment, AVariantNamesARegimeFileAndItsOwnOverrides) {
  test::TempDir tmp;
  writeFileAtomic(tmp.path() / "slow.yaml",
                  "planner:\n  limits:\n    max_speed_m_s: 1.0\nsimulator:\n  vehicle:\n"
                  "    collision_radius_m: 0.35\n");
  writeFileAtomic(tmp.path() / "e.yaml",
                  "approaches: [conventional]\ngain_sets: [conventional]\nseeds: [1]\n"
                  "scenes: [{preset: large_flat, seed: 4}]\n"
                  "variants:\n  - {name: fast}\n"
                  "  - {name: slow, base_config: slow.yaml, config: {planner: {max_extension_m: 2.5}}}\n");
  const auto eps = expandExperiment(loadExperiment(tmp.path() / "e.yaml"));
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].id, "conventional-conventional-fast-large_flat_4-s1");
  EXPECT_EQ(eps[0].config.planner.limits.max_speed_m_s, 3.0);
  EXPECT_EQ(eps[1].config.planner.limits.max_speed_m_s, 1.0);
  EXPECT_EQ(eps[1].config.simulator.vehicle.collision_radius_m, 0.35);
  EXPECT_EQ(eps[1].config.planner.max_extension_m, 2.5);
  EXPECT_EQ(eps[1].config.scene.generator.preset, HousePreset::kLargeFlat);
  // The shipped calibration: both regimes as files.
  const auto cal =
      expandExperiment(loadExperiment(test::sourceDir() / "config/experiments/calibration.yaml"));
  ASSERT_EQ(cal.size(), 2u * 5u * 3u);
  EXPECT_EQ(cal.back().variant, "sc_explorer");
  EXPECT_EQ(cal.back().config.simulator.vehicle.collision_radius_m, 0.35);
  EXPECT_EQ(cal.front().config.planner.limits.max_speed_m_s, 3.0);
  EXPECT_EQ(cal.front().config.episode.eval_period_s, 10.0);
}

TEST(Experiment, AComparisonIsDeclaredAgainstOneOfItsGroupsAtTimesWithinTheEpisode) {
  test::TempDir tmp;
  const std::string base =
      "groups:\n  - {approach: conventional, gain_set: conventional}\n"
      "  - {approach: conservative, gain_set: scx}\n"
      "config:\n  ssc: {model: unet2d, weights: w.pt}\n"
      "scenes: [{preset: house, seed: 2}]\nseeds: [7]\nduration_s: 600\n";
  auto load = [&](const std::string& comparison) {
    writeFileAtomic(tmp.path() / "c.yaml", base + comparison);
    return loadExperiment(tmp.path() / "c.yaml");
  };
  auto error = [&](const std::string& comparison) {
    try {
      load(comparison);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_FALSE(load("").comparison.declared());
  const ExperimentSpec spec = load(
      "comparison:\n  baseline: {approach: conventional, gain_set: conventional}\n"
      "  times_s: [150, 300]\n");
  ASSERT_TRUE(spec.comparison.declared());
  EXPECT_EQ(spec.comparison.baselineGroup(), "conventional+conventional");
  EXPECT_EQ(spec.comparison.times_s, (std::vector<double>{150, 300}));
  EXPECT_EQ(spec.comparison.resamples, 2000);
  EXPECT_NE(error("comparison:\n  baseline: {approach: optimistic, gain_set: scx}\n"
                  "  times_s: [150]\n")
                .find("c.yaml: comparison.baseline: must be one of the experiment's groups"),
            std::string::npos);
  EXPECT_NE(error("comparison:\n  baseline: {approach: conventional, gain_set: conventional}\n"
                  "  times_s: [150, 900]\n")
                .find("comparison.times_s: every time must lie in (0, duration_s = 600]"),
            std::string::npos);
  EXPECT_NE(error("comparison:\n  baseline: {approach: conventional, gain_set: conventional}\n"
                  "  times_s: []\n")
                .find("comparison.times_s"),
            std::string::npos);
  EXPECT_NE(error("comparison:\n  baseline: {approach: conventional, gain_set: conventional}\n"
                  "  times_s: [10]\n  when: now\n")
                .find("comparison.when: unknown key"),
            std::string::npos);
}

// A complete record with `config_yaml` (the files `foresight explore` leaves that
// scripts/export_study.sh keeps).
void writeRecord(const std::filesystem::path& d, const std::string& config_yaml) {
  std::filesystem::create_directories(d);
  writeFileAtomic(d / "config.yaml", config_yaml);
  writeFileAtomic(d / "summary.json", R"({"outcome": "completed", "coverage_over_time": []})");
  writeFileAtomic(d / "timing.json", R"({"total_s": 1.0})");
  writeFileAtomic(d / "metrics.csv", "time_s,map,coverage\n0.000,measured,0.1\n");
  writeFileAtomic(d / "decisions.csv", "time_s,kind\n");
  writeFileAtomic(d / "collisions.csv", "time_s,object\n");
}

TEST(SweepRecord, AResumedSweepKeepsOnlyRecordsWhoseEveryKeptFileIsWhole) {
  // Before, a record counted as done on its config.yaml and summary.json alone: one missing
  // metrics.csv (pruned or copied by hand) was never repaired, and report read it as empty.
  test::TempDir tmp;
  const std::filesystem::path d = tmp.path() / "episode";
  const std::string config = "seed: 1\n";
  auto write = [&] { writeRecord(d, config); };
  write();
  EXPECT_TRUE(validEpisodeRecord(d, config));
  EXPECT_FALSE(validEpisodeRecord(d, "seed: 2\n")) << "another episode's config";
  for (const char* file : {"metrics.csv", "timing.json", "decisions.csv", "collisions.csv", "summary.json"}) {
    write();
    std::filesystem::remove(d / file);
    EXPECT_FALSE(validEpisodeRecord(d, config)) << "without " << file;
  }
  write();
  writeFileAtomic(d / "metrics.csv", "time_s,map,coverage\n");
  EXPECT_FALSE(validEpisodeRecord(d, config)) << "metrics without a row";
  write();
  writeFileAtomic(d / "metrics.csv", "time_s,map,coverage\n0.000,measured,0.1\n10.000,meas");
  EXPECT_FALSE(validEpisodeRecord(d, config)) << "a truncated metrics row";
  write();
  writeFileAtomic(d / "timing.json", "{\"total_s\": ");
  EXPECT_FALSE(validEpisodeRecord(d, config)) << "truncated timing";
  write();
  std::filesystem::remove(d / "trajectory.csv");
  EXPECT_TRUE(validEpisodeRecord(d, config)) << "trajectories are not kept by committed studies";
}

TEST(SweepRecord, ARecordWrittenBeforeAConfigKeyExistedStaysValidWhileTheKeyIsAtItsDefault) {
  // Before, a record counted only if its config.yaml equalled the episode's text: any key added
  // to the config later (at a default that keeps the old behaviour) made every committed record
  // of every study "written for another config", to be run again.
  test::TempDir tmp;
  const std::filesystem::path d = tmp.path() / "episode";
  ForesightConfig c;
  c.seed = 3;
  const std::string now = configToYaml(c);
  const std::string key = "  min_value: ";
  const size_t at = now.find("\n" + key);
  ASSERT_NE(at, std::string::npos) << now;
  const std::string before = now.substr(0, at + 1) + now.substr(now.find('\n', at + 1) + 1);
  ASSERT_EQ(before.find(key), std::string::npos);
  writeRecord(d, before);
  EXPECT_TRUE(validEpisodeRecord(d, now)) << "the key at its default";
  ForesightConfig other = c;
  other.planner.min_value = c.planner.min_value + 5.0;
  EXPECT_FALSE(validEpisodeRecord(d, configToYaml(other))) << "the key at another value";
  other = c;
  other.seed = 4;
  EXPECT_FALSE(validEpisodeRecord(d, configToYaml(other))) << "another episode";
}

// A checkout's experiment file at <root>/config/experiments/study.yaml naming its network as
// <root>/models/<weights> and a scene mesh beside it.
std::filesystem::path writeStudy(const std::filesystem::path& root, const std::string& weights) {
  const auto file = root / "config/experiments/study.yaml";
  std::filesystem::create_directories(file.parent_path());
  writeFileAtomic(file, "name: study\napproaches: [conservative]\ngain_sets: [ssc]\n"
                        "config:\n  ssc: {model: unet2d, weights: ../../models/" + weights + "}\n"
                        "scenes:\n  - {preset: apartment, seed: 4}\nseeds: [1, 2]\nduration_s: 30\n");
  return file;
}

TEST(SweepRecord, AStudyCommittedInOneCheckoutResumesInAnotherWithoutRerunningIt) {
  // Before, a record counted only if its config.yaml equalled the episode's byte for byte; the
  // weights' absolute path differs in another clone, so every record there was deleted and run
  // again (results/headline, resumed from a clone at another path, would have been lost).
  test::TempDir tmp;
  const auto old_file = writeStudy(tmp.path() / "a/foresight", "net.pt");
  const ExperimentSpec old_spec = loadExperiment(old_file);
  const auto out = tmp.path() / "a/foresight/results/study";
  for (const SweepEpisode& e : expandExperiment(old_spec)) {
    EXPECT_NE(configToYaml(e.config).find((tmp.path() / "a/foresight/models/net.pt").string()),
              std::string::npos);
    writeRecord(out / "episodes" / e.id, configToYaml(e.config));
  }
  const auto no_exe = tmp.path() / "no-such-foresight";
  auto quiet = [](const std::string&) {};
  ASSERT_EQ(runSweep(old_spec, out, 1, no_exe, quiet).skipped, 2) << "the records as written";

  // The same tree (the clone and its committed results) at another path.
  std::filesystem::copy(tmp.path() / "a", tmp.path() / "b", std::filesystem::copy_options::recursive);
  const ExperimentSpec spec = loadExperiment(tmp.path() / "b/foresight/config/experiments/study.yaml");
  const auto moved = tmp.path() / "b/foresight/results/study";
  const SweepPreview p = previewSweep(spec, moved);
  EXPECT_EQ(p.summary.skipped, 2);
  EXPECT_TRUE(p.to_run.empty());
  EXPECT_EQ(p.other_checkouts, std::vector<std::filesystem::path>{old_file.parent_path()});
  std::vector<std::string> lines;
  const SweepSummary s = runSweep(spec, moved, 1, no_exe, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(s.skipped, 2);
  EXPECT_EQ(s.failed, 0) << "nothing was run";
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines[0].find("records written from other checkouts"), std::string::npos) << lines[0];
  for (const SweepEpisode& e : expandExperiment(spec)) {
    EXPECT_TRUE(std::filesystem::exists(moved / "episodes" / e.id / "summary.json")) << e.id;
  }
  // The manifest now names this checkout's file and keeps the other, which the records name:
  // a further resume here still reads them.
  EXPECT_EQ(previewSweep(spec, moved).summary.skipped, 2);
  EXPECT_EQ(runSweep(spec, moved, 1, no_exe, quiet).skipped, 2);

  // Rebasing maps the layout, not any file: another network at the same place is another config.
  const ExperimentSpec other = loadExperiment(writeStudy(tmp.path() / "c/foresight", "other.pt"));
  std::filesystem::copy(tmp.path() / "a/foresight/results", tmp.path() / "c/foresight/results",
                        std::filesystem::copy_options::recursive);
  EXPECT_EQ(previewSweep(other, tmp.path() / "c/foresight/results/study").summary.skipped, 0);
}

TEST(SweepRecord, EveryCommittedStudysRecordsStayValidForItsStudyFileAtThisCheckout) {
  // A default changed in config/default.yaml or a config struct changes the expansion of every
  // study file that leaves the key alone: its committed records (results/<study>/) would then
  // be superseded and run again on a resume, and could no longer be re-reported as the study
  // they are. Each finished or running study file pins what it ran with; this holds it to that
  // (before session 21's turns_before_route 4 -> 1, headline_stop25 and five other files
  // would have lost every record).
  const auto results = test::sourceDir() / "results";
  const auto experiments = test::sourceDir() / "config" / "experiments";
  int studies = 0;
  for (const auto& file : test::yamlFilesIn(experiments)) {
    const auto dir = results / file.stem();
    if (!std::filesystem::is_directory(dir / "episodes")) continue;
    int committed = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir / "episodes")) {
      if (std::filesystem::exists(e.path() / "summary.json")) ++committed;
    }
    const SweepPreview p = previewSweep(loadExperiment(file), dir);
    EXPECT_EQ(p.summary.skipped, committed) << file.stem() << ": records no longer valid";
    EXPECT_TRUE(p.superseded.empty()) << file.stem() << ": " << p.superseded.size()
                                      << " records for another config, e.g. " << p.superseded[0];
    ++studies;
  }
  EXPECT_GE(studies, 8) << "results/ holds the finished studies (headline, headline_stop25, ...)";
}

TEST(SweepRecord, ARecordForAnotherConfigIsMovedAsideNotDeleted) {
  // Before, an experiment edited after some episodes ran had their whole records deleted when
  // the sweep reran them; now each is kept under superseded/<id> (a broken one is still removed).
  test::TempDir tmp;
  const ExperimentSpec spec = loadExperiment(writeStudy(tmp.path(), "net.pt"));
  const auto out = tmp.path() / "sweep";
  const auto eps = expandExperiment(spec);
  writeRecord(out / "episodes" / eps[0].id, "seed: 1\n");  // another config, complete
  std::filesystem::create_directories(out / "episodes" / eps[1].id);
  writeFileAtomic(out / "episodes" / eps[1].id / "config.yaml", configToYaml(eps[1].config));
  const SweepPreview p = previewSweep(spec, out);
  EXPECT_EQ(p.summary.skipped, 0);
  ASSERT_EQ(p.to_run.size(), 2u);
  ASSERT_EQ(p.superseded, std::vector<std::string>{eps[0].id});
  EXPECT_FALSE(std::filesystem::exists(out / "sweep.json")) << "a preview writes nothing";
  EXPECT_FALSE(std::filesystem::exists(out / "experiment.yaml")) << "a preview writes nothing";

  std::vector<std::string> lines;
  const SweepSummary s = runSweep(spec, out, 1, tmp.path() / "no-such-foresight",
                                  [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(s.failed, 2);  // no executable: both runs fail, and nothing is lost
  EXPECT_EQ(readFile(out / "superseded" / eps[0].id / "config.yaml"), "seed: 1\n");
  EXPECT_TRUE(std::filesystem::exists(out / "superseded" / eps[0].id / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "superseded" / eps[1].id)) << "not a record";
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  EXPECT_NE(all.find("1 episodes hold complete records for another config"), std::string::npos) << all;
  EXPECT_NE(all.find("moved to " + (out / "superseded" / eps[0].id).string()), std::string::npos) << all;
  // Superseded twice: the earlier one stays.
  writeRecord(out / "episodes" / eps[0].id, "seed: 2\n");
  runSweep(spec, out, 1, tmp.path() / "no-such-foresight", [](const std::string&) {});
  EXPECT_EQ(readFile(out / "superseded" / eps[0].id / "config.yaml"), "seed: 1\n");
  EXPECT_EQ(readFile(out / "superseded" / (eps[0].id + ".2") / "config.yaml"), "seed: 2\n");
}

TEST(SweepRecord, OnlyTheSelectedEpisodesRunAndTheOthersAreLeftAsTheyWere) {
  // `sweep --only`: a study's cheap variants first (an ablation file interleaves a ~45 min
  // PALNet episode with every pair otherwise), the rest by a later call on the same folder.
  test::TempDir tmp;
  const auto file = tmp.path() / "abl.yaml";
  writeFileAtomic(file, "name: abl\napproaches: [conservative]\ngain_sets: [ssc, scx]\n"
                        "config:\n  ssc: {model: unet2d, weights: net.pt}\n"
                        "variants:\n  - {name: cheap, config: {ssc: {rate_hz: 1}}}\n"
                        "  - {name: dear, config: {ssc: {rate_hz: 2}}}\n"
                        "scenes:\n  - {preset: apartment, seed: 4}\nseeds: [1, 2]\nduration_s: 30\n");
  const ExperimentSpec spec = loadExperiment(file);
  const auto eps = expandExperiment(spec);
  ASSERT_EQ(eps.size(), 8u);
  const auto out = tmp.path() / "sweep";
  auto id = [&](const std::string& gain, const std::string& variant, uint64_t seed) {
    for (const SweepEpisode& e : eps) {
      if (e.gain_set == gain && e.variant == variant && e.seed == seed) return e.id;
    }
    ADD_FAILURE() << "no episode " << gain << " " << variant << " " << seed;
    return std::string();
  };
  auto yaml = [&](const std::string& episode) {
    for (const SweepEpisode& e : eps) {
      if (e.id == episode) return configToYaml(e.config);
    }
    return std::string();
  };
  const std::string done = id("ssc", "cheap", 1);
  writeRecord(out / "episodes" / done, yaml(done));
  // A broken folder of an episode left out: the selection does not touch it.
  std::filesystem::create_directories(out / "episodes" / id("scx", "dear", 2));
  writeFileAtomic(out / "episodes" / id("scx", "dear", 2) / "log.txt", "cut short\n");

  const EpisodeSelection cheap = parseEpisodeSelection(spec, {"variant=cheap"});
  const SweepPreview p = previewSweep(spec, out, cheap);
  EXPECT_EQ(p.summary.skipped, 1);
  EXPECT_EQ(p.to_run, (std::vector<std::string>{id("scx", "cheap", 1), id("ssc", "cheap", 2),
                                                id("scx", "cheap", 2)}));
  EXPECT_EQ(p.unselected.size(), 4u);

  std::vector<std::string> lines;
  const SweepSummary s = runSweep(spec, out, 1, tmp.path() / "no-such-foresight",
                                  [&](const std::string& l) { lines.push_back(l); }, cheap);
  EXPECT_EQ(s.skipped, 1);
  EXPECT_EQ(s.failed, 3) << "no executable: the three selected runs fail";
  EXPECT_EQ(s.unselected, 4);
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  EXPECT_NE(all.find("1 of 8 episodes already have valid records; 3 to run, 4 more not selected (--only)"),
            std::string::npos) << all;
  EXPECT_NE(all.find("4/8 (3 failed, 0 running, 4 not selected)"), std::string::npos) << all;
  EXPECT_EQ(readFile(out / "episodes" / id("scx", "dear", 2) / "log.txt"), "cut short\n");
  const auto manifest = nlohmann::json::parse(readFile(out / "sweep.json"));
  EXPECT_EQ(manifest.at("only"), nlohmann::json::array({"variant=cheap"}));
  for (const auto& e : manifest.at("episodes")) {
    const std::string episode = e.at("id");
    const bool ran = e.at("variant") == "cheap" && episode != done;
    EXPECT_EQ(e.at("runs").get<int>(), ran ? 1 : 0) << episode;
    EXPECT_EQ(e.at("status").get<std::string>(), ran ? "failed" : episode == done ? "done" : "pending")
        << episode;
  }

  // Fields combine; values of one field are alternatives.
  const EpisodeSelection both = parseEpisodeSelection(
      spec, {"variant=dear", "seed=2", "group=conservative+scx", "group=conservative+ssc"});
  EXPECT_EQ(previewSweep(spec, out, both).to_run,
            (std::vector<std::string>{id("ssc", "dear", 2), id("scx", "dear", 2)}));
  // Without a selection every episode without a valid record runs again.
  EXPECT_EQ(previewSweep(spec, out).to_run.size(), 7u);

  auto error = [&](const std::vector<std::string>& terms) {
    try {
      parseEpisodeSelection(spec, terms);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error({"variant=palnet"}).find("--only 'variant=palnet': " + file.string() +
                                           " has no variant 'palnet'; its variants: cheap, dear"),
            std::string::npos) << error({"variant=palnet"});
  EXPECT_NE(error({"colour=red"}).find("expected FIELD=VALUE with FIELD one of variant, group, scene, seed"),
            std::string::npos);
  EXPECT_NE(error({"seed"}).find("--only 'seed'"), std::string::npos);
  EXPECT_NE(error({"seed="}).find("--only 'seed='"), std::string::npos);
  EXPECT_NE(error({"scene=apartment_5"}).find("its scenes: apartment_4"), std::string::npos)
      << error({"scene=apartment_5"});
}

TEST(SweepRecord, ACorruptedManifestIsAnErrorNotAReset) {
  test::TempDir tmp;
  const std::filesystem::path out = tmp.path() / "sweep";
  std::filesystem::create_directories(out);
  writeFileAtomic(out / "sweep.json", "{\"episodes\": [{\"id\": ");
  const ExperimentSpec spec = loadExperiment(test::sourceDir() / "config/experiments/smoke.yaml");
  const std::string message = test::invalidArgumentMessage(
      [&] { runSweep(spec, out, 1, tmp.path() / "no-such-foresight", [](const std::string&) {}); });
  EXPECT_NE(message.find((out / "sweep.json").string() + ": not a sweep manifest"), std::string::npos)
      << message;
  EXPECT_FALSE(std::filesystem::exists(out / "episodes")) << "nothing started";
}

}  // namespace
}  // namespace foresight
