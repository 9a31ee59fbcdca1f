// `foresight report`'s statistics on a hand-made sweep folder: means, Student-t confidence
// intervals, improvement over the conventional planner, times to coverage, median runs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "foresight/common/atomic_file.h"
#include "foresight/experiments/report.h"
#include "test_paths.h"

namespace foresight {
namespace {

TEST(ReportStatistics, StudentQuantilesAndConfidenceIntervals) {
  EXPECT_NEAR(studentT975(1), 12.7062, 1e-4);
  EXPECT_NEAR(studentT975(2), 4.3027, 1e-4);
  EXPECT_NEAR(studentT975(10), 2.2281, 1e-4);
  EXPECT_NEAR(studentT975(30), 2.0423, 1e-4);
  EXPECT_NEAR(studentT975(40), 2.021075, 1e-4);
  EXPECT_NEAR(studentT975(100), 1.983972, 1e-4);
  const MeanCi m = meanConfidence95({0.5, 0.6, 0.7, std::nan("")});
  EXPECT_EQ(m.n, 3);
  EXPECT_NEAR(m.mean, 0.6, 1e-12);
  EXPECT_NEAR(m.half_width, 4.3027 * 0.1 / std::sqrt(3.0), 1e-5);
  const MeanCi one = meanConfidence95({0.4});
  EXPECT_EQ(one.n, 1);
  EXPECT_TRUE(std::isnan(one.half_width));
  EXPECT_TRUE(std::isnan(meanConfidence95({}).mean));
}

// One finished episode: coverage samples every 30 s and a metrics.csv for two maps.
// `extra_summary` is added to summary.json's fields (", \"key\": value").
void writeRun(const std::filesystem::path& dir, const std::vector<double>& coverage,
              int collisions, double path, const std::string& extra_summary = "") {
  ensureDirectory(dir);
  std::string cov = "[";
  std::string metrics =
      "time_s,map,coverage,precision_free,recall_occupied,recall_occupied_all,iou_occupied,miou,"
      "observed_fraction,tp_free,fp_free,tp_occupied,fp_occupied,unknown,explorable\n";
  for (size_t i = 0; i < coverage.size(); ++i) {
    const double t = 30.0 * double(i);
    cov += std::string(i ? "," : "") + "{\"time_s\": " + std::to_string(t) +
           ", \"coverage\": " + std::to_string(coverage[i]) + "}";
    metrics += std::to_string(t) + ",measured," + std::to_string(coverage[i]) + ",0.99," +
               std::to_string(coverage[i] / 2) + ",0,0.4,nan,0,0,0,0,0,0,0\n";
    metrics += std::to_string(t) + ",predicted,0.9,0.95,0.7,0,0.3,nan,0,0,0,0,0,0,0\n";
  }
  cov += "]";
  writeFileAtomic(dir / "summary.json",
                  "{\"outcome\": \"completed\", \"sim_time_s\": " +
                      std::to_string(30.0 * double(coverage.size() - 1)) +
                      ", \"path_length_m\": " + std::to_string(path) +
                      ", \"collisions\": " + std::to_string(collisions) +
                      ", \"coverage_over_time\": " + cov + extra_summary + "}\n");
  writeFileAtomic(dir / "metrics.csv", metrics);
}

TEST(ReportStatistics, SyntheticSweepGivesTheHandComputedTables) {
  test::TempDir tmp;
  const auto& d = tmp.path();
  // conventional: final 0.5, 0.6, 0.7; conservative: 0.6, 0.8 (one collision); one failed run.
  writeRun(d / "episodes/a1", {0.1, 0.4, 0.5}, 0, 10);
  writeRun(d / "episodes/a2", {0.2, 0.5, 0.6}, 0, 20);
  writeRun(d / "episodes/a3", {0.3, 0.6, 0.7}, 0, 30);
  writeRun(d / "episodes/b1", {0.3, 0.5, 0.6}, 1, 12);
  writeRun(d / "episodes/b2", {0.4, 0.7, 0.8}, 0, 14);
  auto entry = [](const std::string& id, const std::string& approach, int seed,
                  const std::string& status) {
    return "{\"id\": \"" + id + "\", \"approach\": \"" + approach +
           "\", \"gain_set\": \"conventional\", \"variant\": \"default\", \"scene\": \"house_1\", "
           "\"seed\": " + std::to_string(seed) + ", \"status\": \"" + status +
           "\", \"folder\": \"episodes/" + id + "\"}";
  };
  writeFileAtomic(d / "sweep.json",
                  "{\"episodes\": [" + entry("a1", "conventional", 1, "done") + "," +
                      entry("a2", "conventional", 2, "done") + "," +
                      entry("a3", "conventional", 3, "done") + "," +
                      entry("b1", "conservative", 1, "done") + "," +
                      entry("b2", "conservative", 2, "done") + "," +
                      entry("b3", "conservative", 3, "failed") + "]}\n");
  const std::vector<ReportRun> runs = loadSweepRuns(d);
  ASSERT_EQ(runs.size(), 5u);
  EXPECT_EQ(timeToCoverage(runs[0], 0.5), 60.0);
  EXPECT_EQ(coverageAt(runs[0], 45.0), 0.4);
  EXPECT_TRUE(std::isnan(coverageAt(runs[0], -1.0)));
  EXPECT_TRUE(std::isnan(timeToCoverage(runs[0], 0.9)));
  const std::vector<GroupStats> g = groupStatistics(runs);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].group, "conventional+conventional");
  EXPECT_EQ(g[0].runs, 3);
  EXPECT_NEAR(g[0].final_coverage.mean, 0.6, 1e-9);
  EXPECT_NEAR(g[0].final_coverage.half_width, 4.3027 * 0.1 / std::sqrt(3.0), 1e-5);
  EXPECT_NEAR(g[0].improvement_pct, 0.0, 1e-9);
  EXPECT_EQ(g[0].median_run, "a2");
  // Times to 50 %, interpolated between samples: 60, 30 and 20 s (0.3 at 0 s, 0.6 at 30 s);
  // to 75 % and 90 %: never.
  EXPECT_NEAR(g[0].time_to_50.mean, 110.0 / 3.0, 1e-9);
  EXPECT_EQ(g[0].time_to_50.n, 3);
  EXPECT_EQ(g[0].time_to_75.n, 0);
  EXPECT_EQ(g[0].time_to_90.n, 0);
  // Mean coverage over 60 s (trapezoids): a1 (0.1+0.4)/4 + (0.4+0.5)/4 = 0.35, a2 0.45, a3 0.55.
  EXPECT_NEAR(g[0].auc.mean, 0.45, 1e-9);
  // Every run gains at every sample: no stall.
  EXPECT_NEAR(g[0].longest_stall_s.mean, 0.0, 1e-12);
  EXPECT_NEAR(g[0].path_length_m.mean, 20.0, 1e-9);
  EXPECT_EQ(g[1].group, "conservative+conventional");
  EXPECT_NEAR(g[1].final_coverage.mean, 0.7, 1e-9);
  EXPECT_NEAR(g[1].final_coverage.half_width, 12.7062 * std::sqrt(0.02) / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(g[1].improvement_pct, 100.0 * (0.7 / 0.6 - 1.0), 1e-9);
  EXPECT_NEAR(g[1].half_coverage.mean, 0.6, 1e-9);
  EXPECT_NEAR(g[1].half_improvement_pct, 20.0, 1e-9);
  EXPECT_EQ(g[1].collisions_total, 1);
  EXPECT_EQ(g[1].runs_with_collision, 1);
  EXPECT_EQ(g[1].median_run, "b1");  // the lower median of two
  // Final map quality: measured recall = coverage / 2 per run; predicted constant.
  EXPECT_NEAR(g[0].final_metrics.at("measured").at("recall_occupied").mean, 0.3, 1e-9);
  EXPECT_NEAR(g[1].final_metrics.at("predicted").at("iou_occupied").mean, 0.3, 1e-9);
  EXPECT_NEAR(g[1].final_metrics.at("predicted").at("iou_occupied").half_width, 0.0, 1e-12);

  const std::string md = writeReport(d, d / "report");
  // Coverage at a quarter (15 s: the 0 s sample) and half (30 s) of the longest run.
  EXPECT_NE(md.find("| conventional+conventional | 3 | 20.0 ± 24.8 % | 50.0 ± 24.8 % | +0.0 % | "
                    "60.0 ± 24.8 % | +0.0 % | 0 / 0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| conservative+conventional | 2 | 35.0 ± 63.5 % | 60.0 ± 127.1 % | +20.0 % | "
                    "70.0 ± 127.1 % | +16.7 % | 1 / 1 |"),
            std::string::npos)
      << md;
  for (const char* f : {"report.md", "groups.csv", "coverage_over_time.csv", "coverage.png",
                        "map_quality.png", "collisions.png"}) {
    EXPECT_TRUE(std::filesystem::exists(d / "report" / f)) << f;
  }
  const std::string cot = readFile(d / "report" / "coverage_over_time.csv");
  EXPECT_NE(cot.find("conventional+conventional,30.000,3,0.500000,"), std::string::npos) << cot;
}
// The instrumentation table sums each group's decisions over its runs (not a mean of means):
// 10 decisions at a mean share 0.2 and 30 at 0.6 give (2 + 18) / 40 = 50 %.
TEST(ReportStatistics, TheInstrumentationIsSummedOverTheGroupsDecisions) {
  test::TempDir tmp;
  const auto& d = tmp.path();
  auto instr = [](int n, double share, int same, int start, int other, int none) {
    return ", \"completion_instrumentation\": {\"explore_decisions\": " + std::to_string(n) +
           ", \"mean_completion_share\": " + std::to_string(share) +
           ", \"conventional_same\": " + std::to_string(same) +
           ", \"conventional_other_branch_same_start\": " + std::to_string(start) +
           ", \"conventional_other\": " + std::to_string(other) +
           ", \"conventional_would_not_fly\": " + std::to_string(none) + "}";
  };
  writeRun(d / "episodes/a1", {0.1, 0.4, 0.5}, 0, 10);
  writeRun(d / "episodes/b1", {0.2, 0.5, 0.6}, 0, 10, instr(10, 0.2, 6, 2, 1, 1));
  writeRun(d / "episodes/b2", {0.2, 0.5, 0.7}, 0, 10, instr(30, 0.6, 14, 8, 7, 1));
  auto entry = [](const std::string& id, const std::string& approach, int seed) {
    return "{\"id\": \"" + id + "\", \"approach\": \"" + approach +
           "\", \"gain_set\": \"conventional\", \"variant\": \"default\", \"scene\": \"house_1\", "
           "\"seed\": " + std::to_string(seed) + ", \"status\": \"done\", \"folder\": \"episodes/" +
           id + "\"}";
  };
  writeFileAtomic(d / "sweep.json", "{\"episodes\": [" + entry("a1", "conventional", 1) + "," +
                                        entry("b1", "conservative", 1) + "," +
                                        entry("b2", "conservative", 2) + "]}\n");
  const std::vector<ReportRun> runs = loadSweepRuns(d);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].instrumentation.explore_decisions, 0);
  EXPECT_EQ(runs[2].instrumentation.other, 7);
  EXPECT_NEAR(runs[2].instrumentation.completion_share_sum, 18.0, 1e-9);
  const std::string md = writeReport(d, d / "report");
  EXPECT_NE(md.find("| conservative+conventional | 2 | 40 | 50.0 % | 50.0 % | 25.0 % | 20.0 % | "
                    "5.0 % |"),
            std::string::npos)
      << md;
  // The conventional planner has no instrumented decisions: no row.
  const size_t section = md.find("## What the completion decided");
  ASSERT_NE(section, std::string::npos);
  EXPECT_EQ(md.find("| conventional+conventional | 1 | 0 |", section), std::string::npos) << md;

  // Counts that do not add up are an error naming the file and the field.
  writeRun(d / "episodes/b2", {0.2, 0.5, 0.7}, 0, 10, instr(30, 0.6, 14, 8, 7, 2));
  const std::string e = test::invalidArgumentMessage([&] { loadSweepRuns(d); });
  EXPECT_NE(e.find("b2/summary.json: completion_instrumentation: the four counts must add up to "
                   "explore_decisions"),
            std::string::npos)
      << e;
}
// The tracking section: median of the runs' 95th percentiles, largest maximum; runs recorded
// before the records held the reference are counted apart; an impossible record is an error.
TEST(ReportStatistics, TrackingIsTheMedianOfTheRunsP95AndTheLargestMaximum) {
  test::TempDir tmp;
  const auto& d = tmp.path();
  auto tracking = [](double y95, double ymax, double p95, double pmax) {
    return ", \"tracking\": {\"yaw_error_deg\": {\"p50\": 0.1, \"p95\": " + std::to_string(y95) +
           ", \"max\": " + std::to_string(ymax) + "}, \"position_error_m\": {\"p50\": 0.001, "
           "\"p95\": " + std::to_string(p95) + ", \"max\": " + std::to_string(pmax) + "}}";
  };
  writeRun(d / "episodes/a1", {0.1, 0.4, 0.5}, 0, 10, tracking(1.0, 2.0, 0.01, 0.02));
  writeRun(d / "episodes/a2", {0.1, 0.4, 0.5}, 0, 10, tracking(3.0, 9.5, 0.03, 0.25));
  writeRun(d / "episodes/a3", {0.1, 0.4, 0.5}, 0, 10, tracking(2.0, 4.0, 0.02, 0.04));
  writeRun(d / "episodes/a4", {0.1, 0.4, 0.5}, 0, 10);  // an older record
  writeRun(d / "episodes/b1", {0.1, 0.4, 0.5}, 0, 10);
  auto entry = [](const std::string& id, const std::string& approach, int seed) {
    return "{\"id\": \"" + id + "\", \"approach\": \"" + approach +
           "\", \"gain_set\": \"conventional\", \"variant\": \"default\", \"scene\": \"house_1\", "
           "\"seed\": " + std::to_string(seed) + ", \"status\": \"done\", \"folder\": \"episodes/" +
           id + "\"}";
  };
  writeFileAtomic(d / "sweep.json",
                  "{\"episodes\": [" + entry("a1", "conventional", 1) + "," +
                      entry("a2", "conventional", 2) + "," + entry("a3", "conventional", 3) + "," +
                      entry("a4", "conventional", 4) + "," + entry("b1", "conservative", 1) + "]}\n");
  const std::string md = writeReport(d, d / "report");
  EXPECT_NE(md.find("| conventional+conventional | 3 | 2.0° | 9.5° | 0.020 m | 0.250 m | 1 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| conservative+conventional | 0 | – | – | – | – | 1 |"), std::string::npos)
      << md;
  writeRun(d / "episodes/a2", {0.1, 0.4, 0.5}, 0, 10, tracking(3.0, 2.5, 0.03, 0.25));
  const std::string e = test::invalidArgumentMessage([&] { loadSweepRuns(d); });
  EXPECT_NE(e.find("a2/summary.json: tracking: errors must be 0 <= p95 <= max"), std::string::npos)
      << e;
}

TEST(ReportStatistics, ThePredictedShareOfTheUnknownIsTheLastEvaluationAtOrBeforeEachTime) {
  test::TempDir tmp;
  const auto& d = tmp.path();
  // Runs of 900 s (31 evaluations); b1 and b2 have predicted_unmeasured rows, a1 has none.
  std::vector<double> cov(31);
  for (size_t i = 0; i < cov.size(); ++i) cov[i] = 0.03 * double(i);
  writeRun(d / "episodes/a1", cov, 0, 10);
  auto withShare = [&](const std::string& id, double slope) {
    writeRun(d / "episodes" / id, cov, 0, 10);
    std::string m = readFile(d / "episodes" / id / "metrics.csv");
    for (size_t i = 0; i < cov.size(); ++i) {
      const double share = std::min(1.0, slope * double(i));
      m += std::to_string(30.0 * double(i)) + ",predicted_unmeasured,0.1,0.9,0.5,0,0.3,0.2," +
           std::to_string(share) + ",0,0,0,0,0,0\n";
    }
    writeFileAtomic(d / "episodes" / id / "metrics.csv", m);
  };
  withShare("b1", 0.01);
  withShare("b2", 0.03);
  auto entry = [](const std::string& id, const std::string& gain, int seed) {
    return "{\"id\": \"" + id + "\", \"approach\": \"conservative\", \"gain_set\": \"" + gain +
           "\", \"variant\": \"default\", \"scene\": \"house_1\", \"seed\": " +
           std::to_string(seed) + ", \"status\": \"done\", \"folder\": \"episodes/" + id + "\"}";
  };
  writeFileAtomic(d / "sweep.json", "{\"episodes\": [" + entry("a1", "conventional", 1) + "," +
                                        entry("b1", "scx", 1) + "," + entry("b2", "scx", 2) + "]}\n");
  const auto runs = loadSweepRuns(d);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_TRUE(std::isnan(predictedShareOfUnknown(runs[0], 300.0))) << "no completion";
  EXPECT_DOUBLE_EQ(predictedShareOfUnknown(runs[1], 45.0), 0.01);   // the 30 s evaluation
  EXPECT_DOUBLE_EQ(predictedShareOfUnknown(runs[1], 60.0), 0.02);
  EXPECT_DOUBLE_EQ(predictedShareOfUnknown(runs[2], 900.0), 0.9);
  EXPECT_TRUE(std::isnan(predictedShareOfUnknown(runs[1], -1.0)));
  const std::string md = writeReport(d, d / "report");
  // At 30, 60, 150, 300, 600, 900 s: means of (1 %, 3 %), (2, 6), (5, 15), (10, 30), (20, 60),
  // (30, 90); 95 % half-width of two runs = 12.7062 × |a − b| / 2.
  EXPECT_NE(md.find("| group | runs | at 30 s | at 60 s | at 150 s | at 300 s | at 600 s | at 900 s |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| conservative+scx | 2 | 2.0 ± 12.7 % | 4.0 ± 25.4 % | 10.0 ± 63.5 % | "
                    "20.0 ± 127.1 % | 40.0 ± 254.1 % | 60.0 ± 381.2 % |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("| conservative+conventional | 1 |"), md.rfind("| conservative+conventional | 1 |"))
      << "the group without a completion has no row in that table";
}

// Damaged sweep folders: each is an error naming the file and the field, not a bare "stod",
// a JSON type error, or a read outside the sweep folder.
TEST(ReportStatistics, DamagedRecordsAreErrorsNamingTheFileAndField) {
  test::TempDir tmp;
  const auto& d = tmp.path();
  auto sweep = [&](const std::string& extra, const std::string& folder = "episodes/a1") {
    writeFileAtomic(d / "sweep.json",
                    "{\"episodes\": [{\"id\": \"a1\", \"approach\": \"conventional\", "
                    "\"gain_set\": \"conventional\", \"scene\": \"house_1\", \"seed\": 1, "
                    "\"status\": \"done\", \"folder\": \"" + folder + "\"" + extra + "}]}\n");
  };
  auto error = [&] { return test::invalidArgumentMessage([&] { loadSweepRuns(d); }); };
  writeRun(d / "episodes/a1", {0.1, 0.4, 0.5}, 0, 10);
  sweep("");
  ASSERT_EQ(loadSweepRuns(d).size(), 1u);

  sweep("", "../../etc");
  EXPECT_NE(error().find("sweep.json: episodes[0].folder: got '../../etc', expected 'episodes/a1'"),
            std::string::npos) << error();
  sweep(", \"seed\": \"one\"");
  EXPECT_NE(error().find("sweep.json: episodes[0]: [json.exception"), std::string::npos) << error();

  sweep("");
  std::string metrics = readFile(d / "episodes/a1/metrics.csv");
  const std::string original = metrics;
  metrics.replace(metrics.find(",0.99,"), 6, ",0.9x,");
  writeFileAtomic(d / "episodes/a1/metrics.csv", metrics);
  EXPECT_NE(error().find("metrics.csv: row 2, column precision_free: '0.9x' is not a number"),
            std::string::npos) << error();
  writeFileAtomic(d / "episodes/a1/metrics.csv", original);

  std::string summary = readFile(d / "episodes/a1/summary.json");
  summary.replace(summary.find("\"path_length_m\": "), 17, "\"path_length_m\": \"far\", \"x\": ");
  writeFileAtomic(d / "episodes/a1/summary.json", summary);
  EXPECT_NE(error().find("summary.json: path_length_m: expected a number, found \"far\""),
            std::string::npos) << error();
}

TEST(ReportStatistics, ThePairedAreaIsBrokenDownByScene) {
  // A pooled improvement can come from one scene: per scene, the relative change of the mean
  // AUC and the pairs ahead / behind. Constant curves: a run's AUC is its coverage.
  test::TempDir tmp;
  const auto& d = tmp.path();
  std::string entries;
  auto run = [&](const std::string& id, const std::string& approach, const std::string& scene,
                 int seed, double coverage) {
    writeRun(d / "episodes" / id, {coverage, coverage, coverage}, 0, 10);
    entries += std::string(entries.empty() ? "" : ",") + "{\"id\": \"" + id +
               "\", \"approach\": \"" + approach +
               "\", \"gain_set\": \"scx\", \"variant\": \"default\", \"scene\": \"" + scene +
               "\", \"seed\": " + std::to_string(seed) + ", \"status\": \"done\", \"folder\": "
               "\"episodes/" + id + "\"}";
  };
  // flat_1: baseline 0.5, 0.4; group 0.6, 0.5 (both ahead). flat_2: baseline 0.5, 0.3; group
  // 0.4 (behind), 0.3 (a tie).
  run("a1", "conventional", "flat_1", 1, 0.5);
  run("b1", "conservative", "flat_1", 1, 0.6);
  run("a2", "conventional", "flat_1", 2, 0.4);
  run("b2", "conservative", "flat_1", 2, 0.5);
  run("a3", "conventional", "flat_2", 1, 0.5);
  run("b3", "conservative", "flat_2", 1, 0.4);
  run("a4", "conventional", "flat_2", 2, 0.3);
  run("b4", "conservative", "flat_2", 2, 0.3);
  writeFileAtomic(d / "sweep.json",
                  "{\"comparison\": {\"baseline\": {\"approach\": \"conventional\", "
                  "\"gain_set\": \"scx\"}, \"times_s\": [30], \"resamples\": 200, "
                  "\"seed\": 1}, \"episodes\": [" + entries + "]}\n");
  const std::vector<PairedComparison> p = pairedStatistics(loadSweepRuns(d), loadComparison(d));
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(p[0].by_scene.size(), 2u);
  const auto& s1 = p[0].by_scene[0];
  const auto& s2 = p[0].by_scene[1];
  EXPECT_EQ(s1.scene, "flat_1");
  EXPECT_EQ(s1.pairs, 2);
  EXPECT_NEAR(s1.baseline_mean, 0.45, 1e-9);
  EXPECT_NEAR(s1.group_mean, 0.55, 1e-9);
  EXPECT_NEAR(s1.relative_pct, 100.0 * (0.55 / 0.45 - 1.0), 1e-6);
  EXPECT_EQ(s1.ahead, 2);
  EXPECT_EQ(s1.behind, 0);
  EXPECT_EQ(s2.scene, "flat_2");
  EXPECT_NEAR(s2.relative_pct, 100.0 * (0.35 / 0.4 - 1.0), 1e-6);
  EXPECT_EQ(s2.ahead, 0);
  EXPECT_EQ(s2.behind, 1) << "a tie is neither";
  const std::string md = writeReport(d, d / "report");
  EXPECT_NE(md.find("| flat_1 | 2 | 0.4500 | 0.5500 | +22.2 % | 2 / 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| flat_2 | 2 | 0.4000 | 0.3500 | -12.5 % | 0 / 1 |"), std::string::npos) << md;
  const std::string csv = readFile(d / "report" / "paired_by_scene.csv");
  EXPECT_NE(csv.find("conservative+scx,conventional+scx,all,flat_1,2,0.450000,0.550000,22.222222,2,0\n"),
            std::string::npos) << csv;
}

TEST(ReportStatistics, PairedComparisonAgainstTheDeclaredBaseline) {
  test::TempDir tmp;
  const auto& d = tmp.path();
  // Baseline a1-a3 (seeds 1-3); the group is 0.1 above its pair at every sample; b4 has no
  // pair and is left out.
  const std::vector<std::vector<double>> a = {{0.1, 0.4, 0.5}, {0.2, 0.5, 0.6}, {0.3, 0.6, 0.7}};
  std::string entries;
  auto entry = [&](const std::string& id, const std::string& approach, int seed) {
    entries += std::string(entries.empty() ? "" : ",") + "{\"id\": \"" + id +
               "\", \"approach\": \"" + approach +
               "\", \"gain_set\": \"scx\", \"variant\": \"default\", \"scene\": \"flat_1\", "
               "\"seed\": " + std::to_string(seed) + ", \"status\": \"done\", \"folder\": "
               "\"episodes/" + id + "\"}";
  };
  for (int i = 0; i < 3; ++i) {
    std::vector<double> b = a[size_t(i)];
    for (double& v : b) v += 0.1;
    if (i == 2) b.pop_back();  // b3 stops at 30 s (a collision): its 0.7 is held to 60 s
    writeRun(d / "episodes" / ("a" + std::to_string(i + 1)), a[size_t(i)], 0, 10);
    writeRun(d / "episodes" / ("b" + std::to_string(i + 1)), b, i == 0 ? 1 : 0, 10);
    entry("a" + std::to_string(i + 1), "conventional", i + 1);
    entry("b" + std::to_string(i + 1), "conservative", i + 1);
  }
  writeRun(d / "episodes/b4", {0.9, 0.9, 0.9}, 0, 10);
  entry("b4", "conservative", 4);
  writeFileAtomic(d / "sweep.json",
                  "{\"comparison\": {\"baseline\": {\"approach\": \"conventional\", "
                  "\"gain_set\": \"scx\"}, \"times_s\": [30, 60], \"resamples\": 500, "
                  "\"seed\": 3}, \"episodes\": [" + entries + "]}\n");
  const ExperimentComparison c = loadComparison(d);
  ASSERT_TRUE(c.declared());
  EXPECT_EQ(c.baselineGroup(), "conventional+scx");
  const std::vector<ReportRun> runs = loadSweepRuns(d);
  const std::vector<PairedComparison> p = pairedStatistics(runs, c);
  // b1 collided: the group gets a second entry over the two pairs where neither run did.
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].group, "conservative+scx");
  EXPECT_EQ(p[0].subset, "all");
  EXPECT_EQ(p[0].pairs, 3);
  EXPECT_EQ(p[0].collisions_group, 1);
  EXPECT_EQ(p[0].collisions_baseline, 0);
  auto metric = [&](const std::string& map, const std::string& name) {
    for (const PairedMetric& m : p[0].metrics) {
      if (m.map == map && m.name == name) return m;
    }
    ADD_FAILURE() << "no metric " << map << " " << name;
    return PairedMetric{};
  };
  // Every pair differs by exactly 0.1: so do the mean and every bootstrap resample.
  const PairedMetric at30 = metric("measured", "coverage at 30 s");
  EXPECT_EQ(at30.pairs, 3);
  EXPECT_NEAR(at30.diff_mean, 0.1, 1e-12);
  EXPECT_NEAR(at30.diff_low, 0.1, 1e-12);
  EXPECT_NEAR(at30.diff_high, 0.1, 1e-12);
  EXPECT_NEAR(at30.relative_pct, 100.0 * (0.6 / 0.5 - 1.0), 1e-9);
  // No "completed" map in these records: the measured map stands for it. At 60 s, b3 (stopped
  // at 30 s) holds 0.7, its pair has reached 0.7: differences 0.1, 0.1, 0.
  EXPECT_NEAR(metric("completed", "coverage at 60 s").diff_mean, 0.2 / 3.0, 1e-12);
  EXPECT_NEAR(metric("measured", "coverage at 60 s").group_mean, (0.6 + 0.7 + 0.7) / 3.0, 1e-12);
  // Times to 50 %: baseline 60, 30, 20 s; group 30, 20, 10 s. Differences −30, −10, −10.
  const PairedMetric t50 = metric("measured", "time to 50 %");
  EXPECT_TRUE(t50.lower_is_better);
  EXPECT_NEAR(t50.baseline_mean, 110.0 / 3.0, 1e-9);
  EXPECT_NEAR(t50.group_mean, 20.0, 1e-9);
  EXPECT_NEAR(t50.diff_mean, -50.0 / 3.0, 1e-9);
  EXPECT_NEAR(t50.relative_pct, 100.0 * (1.0 - 20.0 / (110.0 / 3.0)), 1e-9);
  EXPECT_GE(t50.diff_low, -30.0 - 1e-12);
  EXPECT_LE(t50.diff_high, -10.0 + 1e-12);
  EXPECT_LT(t50.diff_low, t50.diff_mean);
  EXPECT_GT(t50.diff_high, t50.diff_mean);
  // 75 %: only b3 reaches it, a3 never: no pair.
  EXPECT_EQ(metric("measured", "time to 75 %").pairs, 0);
  // Without the collided pair (a1, b1): times to 50 % baseline 30, 20 s, group 20, 10 s.
  EXPECT_EQ(p[1].group, "conservative+scx");
  EXPECT_EQ(p[1].subset, "neither_collided");
  EXPECT_EQ(p[1].pairs, 2);
  EXPECT_EQ(p[1].collisions_group, 0);
  for (const PairedMetric& m : p[1].metrics) {
    if (m.map != "measured" || m.name != "time to 50 %") continue;
    EXPECT_EQ(m.pairs, 2);
    EXPECT_NEAR(m.baseline_mean, 25.0, 1e-9);
    EXPECT_NEAR(m.group_mean, 15.0, 1e-9);
    EXPECT_NEAR(m.relative_pct, 40.0, 1e-9);
  }
  // The seeded bootstrap is reproducible: a second computation gives the same intervals.
  const std::vector<PairedComparison> q = pairedStatistics(runs, c);
  ASSERT_EQ(q[0].metrics.size(), p[0].metrics.size());
  for (size_t i = 0; i < p[0].metrics.size(); ++i) {
    EXPECT_TRUE(q[0].metrics[i].diff_low == p[0].metrics[i].diff_low ||
                (std::isnan(q[0].metrics[i].diff_low) && std::isnan(p[0].metrics[i].diff_low)))
        << p[0].metrics[i].name;
  }
  const std::string md = writeReport(d, d / "report");
  EXPECT_NE(md.find("## Paired comparison with conventional+scx"), std::string::npos) << md;
  EXPECT_NE(md.find("| measured | coverage at 30 s | 3/3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("### conservative+scx vs conventional+scx, only the pairs where neither run "
                    "collided\n\n2 pairs"),
            std::string::npos)
      << md;
  EXPECT_TRUE(std::filesystem::exists(d / "report" / "paired.csv"));
}

// A study can be read against a baseline that an earlier study flew (report --baseline-from):
// every variant of the study pairs with the other folder's baseline runs by scene and seed; the
// study's own runs of the baseline's group are a group like any other.
TEST(ReportStatistics, ABaselineFromAnotherSweepPairsWithEveryVariantBySceneAndSeed) {
  test::TempDir tmp;
  const std::filesystem::path ref = tmp.path() / "earlier", study = tmp.path() / "study";
  // Sweep entries; `entries` collects them per folder.
  auto add = [](std::string* entries, const std::filesystem::path& dir, const std::string& id,
                const std::string& approach, const std::string& variant, int seed,
                const std::vector<double>& coverage) {
    writeRun(dir / "episodes" / id, coverage, 0, 10);
    *entries += std::string(entries->empty() ? "" : ",") + "{\"id\": \"" + id +
                "\", \"approach\": \"" + approach + "\", \"gain_set\": \"scx\", \"variant\": \"" +
                variant + "\", \"scene\": \"flat_1\", \"seed\": " + std::to_string(seed) +
                ", \"status\": \"done\", \"folder\": \"episodes/" + id + "\"}";
  };
  std::string r, s;
  add(&r, ref, "a1", "conventional", "default", 1, {0.1, 0.4, 0.5});
  add(&r, ref, "a2", "conventional", "default", 2, {0.2, 0.5, 0.6});
  add(&r, ref, "c1", "conservative", "default", 1, {0.3, 0.3, 0.3});
  writeFileAtomic(ref / "sweep.json",
                  "{\"comparison\": {\"baseline\": {\"approach\": \"conventional\", "
                  "\"gain_set\": \"scx\"}, \"times_s\": [30], \"resamples\": 200, "
                  "\"seed\": 1}, \"episodes\": [" + r + "]}\n");
  // The study: two variants of conservative, 0.1 and 0.2 above the earlier conventional runs at
  // every sample, and a conventional run of its own. It declares no comparison.
  add(&s, study, "b1", "conservative", "v1", 1, {0.2, 0.5, 0.6});
  add(&s, study, "b2", "conservative", "v1", 2, {0.3, 0.6, 0.7});
  add(&s, study, "d1", "conservative", "v2", 1, {0.3, 0.6, 0.7});
  add(&s, study, "d2", "conservative", "v2", 2, {0.4, 0.7, 0.8});
  add(&s, study, "a1", "conventional", "v1", 1, {0.9, 0.9, 0.9});
  writeFileAtomic(study / "sweep.json", "{\"episodes\": [" + s + "]}\n");

  const ExperimentComparison c = loadComparison(ref);
  std::vector<ReportRun> runs = loadSweepRuns(study);
  const std::vector<ReportRun> baseline = loadBaselineRuns(ref, c);
  ASSERT_EQ(baseline.size(), 2u) << "only the baseline group's runs";
  EXPECT_EQ(baseline[0].group, "conventional+scx (earlier)");
  EXPECT_TRUE(baseline[0].reference);
  runs.insert(runs.end(), baseline.begin(), baseline.end());
  const std::vector<PairedComparison> p = pairedStatistics(runs, c);
  ASSERT_EQ(p.size(), 3u);
  auto at30 = [](const PairedComparison& pc) {
    for (const PairedMetric& m : pc.metrics) {
      if (m.map == "measured" && m.name == "coverage at 30 s") return m;
    }
    ADD_FAILURE() << "no coverage at 30 s";
    return PairedMetric{};
  };
  EXPECT_EQ(p[0].group, "conservative+scx/v1");
  EXPECT_EQ(p[0].baseline, "conventional+scx (earlier)");
  EXPECT_EQ(p[0].pairs, 2);
  EXPECT_NEAR(at30(p[0]).diff_mean, 0.1, 1e-12);
  EXPECT_EQ(p[1].group, "conservative+scx/v2");
  EXPECT_EQ(p[1].pairs, 2);
  EXPECT_NEAR(at30(p[1]).diff_mean, 0.2, 1e-12);
  // The study's own conventional run is compared, not taken as the baseline.
  EXPECT_EQ(p[2].group, "conventional+scx/v1");
  EXPECT_EQ(p[2].pairs, 1);
  EXPECT_NEAR(at30(p[2]).diff_mean, 0.9 - 0.4, 1e-12);

  // The report: the comparison as the earlier sweep declared it; its runs in the tables.
  ReportOptions options;
  options.baseline_from = ref;
  const std::string md = writeReport(study, study / "report", options);
  EXPECT_NE(md.find("5 finished episodes, and 2 baseline runs of conventional+scx read from"),
            std::string::npos) << md;
  EXPECT_NE(md.find("(as that sweep declared it)"), std::string::npos) << md;
  EXPECT_NE(md.find("### conservative+scx/v2 vs conventional+scx (earlier)\n\n2 pairs"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| conventional+scx (earlier) | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| measured | coverage at 30 s | 2/2 | 0.4500 | 0.6500 |"), std::string::npos)
      << md;
  // Another baseline group of the earlier sweep, by name.
  options.baseline_approach = "conservative";
  options.baseline_gain_set = "scx";
  const std::string by_name = writeReport(study, study / "report2", options);
  EXPECT_NE(by_name.find("### conservative+scx/v1 vs conservative+scx (earlier)\n\n1 pair;"),
            std::string::npos) << by_name;
  EXPECT_NE(by_name.find("and 1 baseline run of conservative+scx read from"), std::string::npos)
      << by_name;
  EXPECT_NE(by_name.find("(named by --baseline)"), std::string::npos) << by_name;
  EXPECT_NE(by_name.find("| measured | coverage at 30 s | 1/1 | 0.3000 | 0.5000 |"),
            std::string::npos) << by_name;

  // A group the earlier sweep did not fly; a baseline with several variants; no declaration.
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  options.baseline_approach = "optimistic";
  EXPECT_NE(message([&] { writeReport(study, study / "report3", options); })
                .find("earlier/sweep.json: no finished run of optimistic+scx to pair with"),
            std::string::npos);
  ExperimentComparison conservative = c;
  conservative.baseline_approach = "conservative";
  EXPECT_NE(message([&] { loadBaselineRuns(study, conservative); })
                .find("more than one run of conservative+scx on flat_1 seed 1 (several variants)"),
            std::string::npos);
  options = ReportOptions{};
  writeFileAtomic(ref / "sweep.json", "{\"episodes\": [" + r + "]}\n");  // no comparison
  options.baseline_from = ref;
  EXPECT_NE(message([&] { writeReport(study, study / "report5", options); })
                .find("declares a comparison: name the baseline group with --baseline"),
            std::string::npos);
}
}  // namespace
}  // namespace foresight
