#pragma once
/// `foresight report`: a sweep folder in, the thesis's tables and figures out (chapter 5):
/// coverage over time per approach with the mean and a 95 % confidence band over runs, the
/// final precision of free / recall of occupied / IoU for every map, collisions, time to 50 and
/// 90 % coverage, path length, and the snapshots of each group's median run.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "foresight/experiments/experiment.h"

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
  /// summary.json's completion_instrumentation (explore decisions of a planner that uses the
  /// completion; absent, `explore_decisions` 0, for the others and for older records): how many
  /// decisions chose the branch the conventional gain would have chosen on the same tree, another
  /// branch with the same first segment, another first segment, or one where the conventional
  /// gain would not have flown; and the completion terms' share of the chosen value, summed.
  struct Instrumentation {
    int explore_decisions = 0, same = 0, same_start = 0, other = 0, would_not_fly = 0;
    double completion_share_sum = 0;
  } instrumentation;
  /// summary.json's tracking (absent, `recorded` false, in records made before it existed): how
  /// far the vehicle's yaw and position were from the reference it was flying, over its frames.
  struct Tracking {
    bool recorded = false;
    double yaw_p95_deg = 0, yaw_max_deg = 0, position_p95_m = 0, position_max_m = 0;
  } tracking;
  /// A baseline run read from another sweep folder (report --baseline-from): where any run is,
  /// the paired comparison's baseline is made of these alone, paired by scene and seed.
  bool reference = false;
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
/// The share of the measured map's unknown explorable space that the predicted map covers, at
/// the run's last evaluation at or before `time_s`: metrics.csv's `predicted_unmeasured`
/// observed fraction (NaN for a run without a completion, or before its first evaluation). With
/// the `scx` gain's unknown weight 0 this is all of the unknown space the gain can value.
double predictedShareOfUnknown(const ReportRun& run, double time_s);

/// One metric of a paired comparison: per pair (same variant, scene and seed) the group's value
/// minus the baseline's, over the pairs where both are finite.
struct PairedMetric {
  std::string name;        ///< e.g. "coverage at 300 s", "time to 75 %"
  std::string map;         ///< measured | completed
  bool lower_is_better = false;  ///< times: the relative figure is "% sooner"
  int pairs = 0, pairs_total = 0;
  double baseline_mean = 0, group_mean = 0;
  /// Mean paired difference and its seeded bootstrap 95 % percentile interval.
  double diff_mean = 0, diff_low = 0, diff_high = 0;
  /// Relative change of the means, % (for times: 100·(1 − group/baseline), "sooner"), with its
  /// bootstrap interval over the same resamples.
  double relative_pct = 0, relative_low = 0, relative_high = 0;
};

struct PairedComparison {
  std::string group, baseline;
  /// Which pairs: "all", or "neither_collided" (only the pairs where neither run collided; a
  /// second entry for the group, present when a collision removed a pair and two or more stay).
  std::string subset = "all";
  int pairs = 0;
  int collisions_group = 0, collisions_baseline = 0;
  std::vector<PairedMetric> metrics;
  /// Per pair, the first time the two trajectories are more than 0.1 m apart (from
  /// trajectory.csv where the records hold it; NaN where not, or never).
  std::vector<double> divergence_s;
  /// Per scene (in name order), the measured map's mean coverage (AUC) of the pairs on it: the
  /// relative change of the means, and in how many pairs the group's was larger (ahead) or
  /// smaller (behind) than its baseline's — whether a pooled figure holds on every scene.
  struct SceneAuc {
    std::string scene;
    int pairs = 0, ahead = 0, behind = 0;
    double baseline_mean = 0, group_mean = 0, relative_pct = 0;
  };
  std::vector<SceneAuc> by_scene;
};

/// The comparison of every group with `c`'s baseline, pair by pair (DESIGN.md §7): coverage at
/// the declared times, the coverage curve's area over the run and its first kEarlyWindowS, and
/// the times to 50 / 75 / 90 % coverage and to 75 % of the scene's ceiling (the largest final
/// coverage any run of the study reached on that scene), for the measured map and the map with
/// completions ("completed", the measured map where a run has no predicted map). A group with a
/// collided pair gets a second entry over the pairs where neither run collided.
std::vector<PairedComparison> pairedStatistics(const std::vector<ReportRun>& runs,
                                               const ExperimentComparison& c);
/// The comparison a sweep folder's sweep.json declares (not declared() if none).
ExperimentComparison loadComparison(const std::filesystem::path& sweep_dir);

/// The finished runs of `c`'s baseline group in another sweep folder, as reference runs
/// (`reference` set; group "<approach>+<gain set> (<folder name>)"), so that a study can be read
/// against a baseline an earlier study flew instead of flying it again. Throws
/// std::invalid_argument naming the folder when it holds no run of that group, or more than one
/// for a scene and seed (several variants: which one would be the baseline is not said).
std::vector<ReportRun> loadBaselineRuns(const std::filesystem::path& sweep_dir,
                                        const ExperimentComparison& c);

/// What `foresight report` compares against, where not the sweep's own declaration.
struct ReportOptions {
  /// Another sweep folder whose runs of the baseline group are the baseline (empty: this
  /// sweep's own). The comparison's times, resamples and seed are this sweep's declaration, or
  /// that folder's where this sweep declares none.
  std::filesystem::path baseline_from;
  /// The baseline group instead of the declared one (both empty: as declared).
  std::string baseline_approach, baseline_gain_set;
};

/// Writes into `out_dir`: report.md, groups.csv, coverage_over_time.csv, (with a declared
/// comparison) paired.csv and paired_by_scene.csv, coverage.png,
/// map_quality.png, collisions.png and snapshots/ (median run of each group: measured and
/// predicted maps with the path; each scene once). Returns the Markdown.
std::string writeReport(const std::filesystem::path& sweep_dir, const std::filesystem::path& out_dir,
                        const ReportOptions& options = {});

}  // namespace foresight
