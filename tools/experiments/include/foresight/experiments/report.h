#pragma once
/// `foresight report`: a sweep folder in, the thesis's tables and figures out (chapter 5):
/// coverage over time per approach with the mean and a 95 % confidence band over runs, the
/// final precision of free / recall of occupied / IoU for every map, collisions, time to 50 and
/// 90 % coverage, path length, and the snapshots of each group's median run.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace foresight {

/// Student's t quantile t(0.975, dof) (two-sided 95 %), dof ≥ 1.
double studentT975(int dof);

struct MeanCi {
  int n = 0;
  double mean = 0;
  double half_width = 0;  ///< t(0.975, n−1)·s/√n; NaN for n < 2
};
/// Mean and 95 % confidence half-width of the finite values of `v` (NaN mean if none).
MeanCi meanConfidence95(const std::vector<double>& v);

struct ReportRun {
  std::string id, group, approach, gain_set, variant, scene;
  uint64_t seed = 0;
  std::filesystem::path dir;
  int collisions = 0;
  double path_length_m = 0, sim_time_s = 0;
  std::vector<std::pair<double, double>> coverage;  ///< (time s, coverage of the measured map)
  /// metrics.csv: map → metric → (time s, value).
  std::map<std::string, std::map<std::string, std::vector<std::pair<double, double>>>> series;
};

/// The finished episodes of a sweep folder (sweep.json; episodes whose status is "done").
/// Throws std::invalid_argument naming the file when sweep.json or a record is unreadable.
std::vector<ReportRun> loadSweepRuns(const std::filesystem::path& sweep_dir);

/// Group label of a run: "approach+gain" (plus "/variant" when the sweep has several).
struct GroupStats {
  std::string group;
  int runs = 0;
  MeanCi final_coverage;
  double improvement_pct = 0;  ///< mean final coverage vs. the conventional+conventional group
  /// Coverage at a quarter and at half of the longest run (the last sample at or before), where
  /// planners differ before the house is explored; and its improvement as above.
  MeanCi quarter_coverage, half_coverage;
  double half_improvement_pct = 0;
  int collisions_total = 0, runs_with_collision = 0;
  MeanCi time_to_50, time_to_75, time_to_90;  ///< over the runs that reached it (interpolated)
  /// Mean coverage over the run and over its first kEarlyWindowS (the area under the curve per
  /// second, pipeline/coverage_curve.h), and the longest stall below 90 % coverage.
  MeanCi auc, auc_early, longest_stall_s;
  MeanCi path_length_m;
  /// map → metric → final value over runs (precision_free, recall_occupied, iou_occupied).
  std::map<std::string, std::map<std::string, MeanCi>> final_metrics;
  std::string median_run;  ///< id of the run with the median final coverage
};
std::vector<GroupStats> groupStatistics(const std::vector<ReportRun>& runs);

/// The report's early window for the coverage curve's area (the episode default's).
inline constexpr double kEarlyWindowS = 300.0;
/// First time the run's coverage reaches `fraction`, interpolated between the samples either
/// side (NaN if never).
double timeToCoverage(const ReportRun& run, double fraction);
/// Simulated duration of the longest run (the report's time axis; coverage at ¼ and ½ of it).
double longestRun(const std::vector<ReportRun>& runs);
/// The run's coverage at the last sample at or before `time_s` (NaN if none).
double coverageAt(const ReportRun& run, double time_s);

/// Writes into `out_dir`: report.md, groups.csv, coverage_over_time.csv, coverage.png,
/// map_quality.png, collisions.png and snapshots/ (median run of each group: measured and
/// predicted maps with the path; each scene once). Returns the Markdown.
std::string writeReport(const std::filesystem::path& sweep_dir, const std::filesystem::path& out_dir);

}  // namespace foresight
