#include "foresight/experiments/report.h"

#include "foresight/pipeline/replay.h"


#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>
#include <sstream>

#include "foresight/common/atomic_file.h"
#include "foresight/common/random.h"
#include "foresight/io/plot.h"
#include "foresight/io/record_csv.h"
#include "foresight/io/record_text.h"
#include "foresight/pipeline/coverage_curve.h"

namespace foresight {
namespace {

using io::fixed;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json readJson(const std::filesystem::path& file) {
  try {
    return nlohmann::json::parse(readFile(file));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file.string() + ": not valid JSON: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
}

// A number of a record (null: a NaN the writer could not write as JSON); else an error naming
// the file and the field.
double number(const nlohmann::json& v, const std::string& where) {
  if (v.is_null()) return kNaN;
  if (!v.is_number()) throw std::invalid_argument(where + ": expected a number, found " + v.dump());
  return v.get<double>();
}

struct Vec3dPlain {
  double x = 0, y = 0, z = 0;
};

// metrics.csv: time_s,map,<metric columns>.
void readMetrics(const std::filesystem::path& file, ReportRun* run) {
  const io::RecordCsv csv = io::readRecordCsv(file);
  if (csv.header.size() < 3 || csv.header[0] != "time_s" || csv.header[1] != "map") {
    std::string head;
    for (const std::string& h : csv.header) head += (head.empty() ? "" : ",") + h;
    throw std::invalid_argument(file.string() + ": not an episode metrics.csv (header '" + head + "')");
  }
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    const double t = csv.number(i, 0);
    for (size_t k = 2; k < csv.header.size(); ++k) {
      run->series[csv.rows[i][1]][csv.header[k]].emplace_back(t, csv.number(i, k));
    }
  }
}

double finalValue(const std::vector<std::pair<double, double>>& s) {
  return s.empty() ? kNaN : s.back().second;
}

std::string meanCi(const MeanCi& m, int digits, double scale = 1.0) {
  if (m.n == 0 || std::isnan(m.mean)) return "–";
  std::string s = fixed(scale * m.mean, digits);
  if (m.n >= 2) s += " ± " + fixed(scale * m.half_width, digits);
  return s;
}

// Per time: mean and band of `value(run)` over the runs that have a sample at that time.
struct TimeSeriesStats {
  std::vector<double> t, mean, low, high;
};
TimeSeriesStats overTime(const std::vector<const ReportRun*>& runs,
                         const std::function<const std::vector<std::pair<double, double>>*(
                             const ReportRun&)>& series) {
  std::map<long, std::vector<double>> at;
  for (const ReportRun* r : runs) {
    const auto* s = series(*r);
    if (!s) continue;
    for (const auto& [t, v] : *s) at[std::lround(t * 1000.0)].push_back(v);
  }
  TimeSeriesStats out;
  for (const auto& [ms, values] : at) {
    const MeanCi m = meanConfidence95(values);
    out.t.push_back(ms / 1000.0);
    out.mean.push_back(m.mean);
    const double h = std::isnan(m.half_width) ? 0.0 : m.half_width;
    out.low.push_back(m.mean - h);
    out.high.push_back(m.mean + h);
  }
  return out;
}

}  // namespace

double studentT975(int dof) {
  static const double table[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646,
                                 2.3060,  2.2622, 2.2281, 2.2010, 2.1788, 2.1604, 2.1448,
                                 2.1314,  2.1199, 2.1098, 2.1009, 2.0930, 2.0860, 2.0796,
                                 2.0739,  2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484,
                                 2.0452,  2.0423};
  if (dof < 1) return kNaN;
  if (dof <= 30) return table[dof - 1];
  // Cornish–Fisher expansion about the normal quantile; < 1e-4 off for dof > 30.
  const double z = 1.959964, g = 1.0 / dof;
  return z + (z * z * z + z) / 4.0 * g + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / 96.0 * g * g;
}

MeanCi meanConfidence95(const std::vector<double>& v) {
  MeanCi m;
  double sum = 0;
  for (double x : v) {
    if (std::isfinite(x)) sum += x, ++m.n;
  }
  if (m.n == 0) {
    m.mean = m.half_width = kNaN;
    return m;
  }
  m.mean = sum / m.n;
  if (m.n < 2) {
    m.half_width = kNaN;
    return m;
  }
  double ss = 0;
  for (double x : v) {
    if (std::isfinite(x)) ss += (x - m.mean) * (x - m.mean);
  }
  m.half_width = studentT975(m.n - 1) * std::sqrt(ss / (m.n - 1)) / std::sqrt(double(m.n));
  return m;
}

std::vector<ReportRun> loadSweepRuns(const std::filesystem::path& dir) {
  const nlohmann::json sweep = readJson(dir / "sweep.json");
  const std::string file = (dir / "sweep.json").string();
  if (!sweep.contains("episodes") || !sweep["episodes"].is_array()) {
    throw std::invalid_argument(file + ": no 'episodes' list (not a sweep folder)");
  }
  std::set<std::string> variants;
  for (const auto& e : sweep["episodes"]) variants.insert(e.value("variant", "default"));
  std::vector<ReportRun> runs;
  for (size_t i = 0; i < sweep["episodes"].size(); ++i) {
    const auto& e = sweep["episodes"][i];
    const std::string entry = file + ": episodes[" + std::to_string(i) + "]";
    ReportRun r;
    try {
      if (!e.is_object()) throw std::invalid_argument(entry + ": expected an object");
      if (e.value("status", "") != "done") continue;
      r.id = e.at("id");
      r.approach = e.at("approach");
      r.gain_set = e.at("gain_set");
      r.variant = e.value("variant", "default");
      r.scene = e.at("scene");
      r.seed = e.at("seed");
      const std::string folder = e.at("folder");
      // A record folder of this sweep, never a path out of it.
      if (folder != "episodes/" + r.id || r.id.find_first_of("/\\") != std::string::npos ||
          r.id == "." || r.id == "..") {
        throw std::invalid_argument(entry + ".folder: got '" + folder + "', expected 'episodes/" +
                                    r.id + "' (a folder of this sweep)");
      }
      r.dir = dir / folder;
    } catch (const nlohmann::json::exception& x) {
      throw std::invalid_argument(entry + ": " + x.what());
    }
    r.group = r.approach + "+" + r.gain_set + (variants.size() > 1 ? "/" + r.variant : "");
    const std::filesystem::path summary = r.dir / "summary.json";
    const nlohmann::json s = readJson(summary);
    try {
      r.collisions = s.at("collisions");
      r.path_length_m = number(s.at("path_length_m"), summary.string() + ": path_length_m");
      r.sim_time_s = number(s.at("sim_time_s"), summary.string() + ": sim_time_s");
      if (s.contains("completion_instrumentation")) {
        const auto& k = s.at("completion_instrumentation");
        const std::string where = summary.string() + ": completion_instrumentation";
        ReportRun::Instrumentation& in = r.instrumentation;
        in.explore_decisions = k.at("explore_decisions");
        in.same = k.at("conventional_same");
        in.same_start = k.at("conventional_other_branch_same_start");
        in.other = k.at("conventional_other");
        in.would_not_fly = k.at("conventional_would_not_fly");
        in.completion_share_sum =
            number(k.at("mean_completion_share"), where + ".mean_completion_share") *
            in.explore_decisions;
        if (in.explore_decisions < 0 ||
            in.same + in.same_start + in.other + in.would_not_fly != in.explore_decisions) {
          throw std::invalid_argument(where + ": the four counts must add up to explore_decisions");
        }
      }
      if (s.contains("tracking")) {
        const auto& k = s.at("tracking");
        const std::string where = summary.string() + ": tracking";
        ReportRun::Tracking& t = r.tracking;
        t.recorded = true;
        t.yaw_p95_deg = number(k.at("yaw_error_deg").at("p95"), where + ".yaw_error_deg.p95");
        t.yaw_max_deg = number(k.at("yaw_error_deg").at("max"), where + ".yaw_error_deg.max");
        t.position_p95_m =
            number(k.at("position_error_m").at("p95"), where + ".position_error_m.p95");
        t.position_max_m =
            number(k.at("position_error_m").at("max"), where + ".position_error_m.max");
        if (!(t.yaw_p95_deg >= 0 && t.yaw_p95_deg <= t.yaw_max_deg && t.yaw_max_deg <= 180 &&
              t.position_p95_m >= 0 && t.position_p95_m <= t.position_max_m)) {
          throw std::invalid_argument(where + ": errors must be 0 <= p95 <= max (yaw <= 180 deg)");
        }
      }
      for (const auto& c : s.at("coverage_over_time")) {
        r.coverage.emplace_back(number(c.at("time_s"), summary.string() + ": coverage_over_time"),
                                number(c.at("coverage"), summary.string() + ": coverage_over_time"));
      }
    } catch (const nlohmann::json::exception& x) {
      throw std::invalid_argument(summary.string() + ": " + x.what());
    }
    readMetrics(r.dir / "metrics.csv", &r);
    runs.push_back(std::move(r));
  }
  return runs;
}

double timeToCoverage(const ReportRun& run, double fraction) {
  return foresight::timeToCoverage(run.coverage, fraction);
}

double longestRun(const std::vector<ReportRun>& runs) {
  double longest = 0;
  for (const ReportRun& r : runs) longest = std::max(longest, r.sim_time_s);
  return longest;
}

double coverageAt(const ReportRun& run, double time_s) {
  double c = kNaN;
  for (const auto& [t, v] : run.coverage) {
    if (t <= time_s + 1e-9) c = v;
  }
  return c;
}

double predictedShareOfUnknown(const ReportRun& run, double time_s) {
  const auto map = run.series.find("predicted_unmeasured");
  if (map == run.series.end()) return kNaN;
  const auto s = map->second.find("observed_fraction");
  if (s == map->second.end()) return kNaN;
  double v = kNaN;
  for (const auto& [t, x] : s->second) {
    if (t <= time_s + 1e-9) v = x;
  }
  return v;
}

std::vector<GroupStats> groupStatistics(const std::vector<ReportRun>& runs) {
  const double longest = longestRun(runs);
  std::vector<std::string> order;
  std::map<std::string, std::vector<const ReportRun*>> by;
  for (const ReportRun& r : runs) {
    if (!by.count(r.group)) order.push_back(r.group);
    by[r.group].push_back(&r);
  }
  std::vector<GroupStats> out;
  for (const std::string& g : order) {
    const auto& rs = by[g];
    GroupStats s;
    s.group = g;
    s.runs = int(rs.size());
    std::vector<double> cov, quarter, half, t50, t75, t90, path, auc, auc_early, stall;
    for (const ReportRun* r : rs) {
      cov.push_back(r->coverage.empty() ? kNaN : r->coverage.back().second);
      quarter.push_back(coverageAt(*r, longest / 4));
      half.push_back(coverageAt(*r, longest / 2));
      t50.push_back(timeToCoverage(*r, 0.5));
      t75.push_back(timeToCoverage(*r, 0.75));
      t90.push_back(timeToCoverage(*r, 0.9));
      auc.push_back(coverageAuc(r->coverage));
      auc_early.push_back(coverageAuc(r->coverage, kEarlyWindowS));
      stall.push_back(longestStall(r->coverage, 0.9));
      path.push_back(r->path_length_m);
      s.collisions_total += r->collisions;
      s.runs_with_collision += r->collisions > 0;
    }
    s.final_coverage = meanConfidence95(cov);
    s.quarter_coverage = meanConfidence95(quarter);
    s.half_coverage = meanConfidence95(half);
    s.time_to_50 = meanConfidence95(t50);
    s.time_to_75 = meanConfidence95(t75);
    s.time_to_90 = meanConfidence95(t90);
    s.auc = meanConfidence95(auc);
    s.auc_early = meanConfidence95(auc_early);
    s.longest_stall_s = meanConfidence95(stall);
    s.path_length_m = meanConfidence95(path);
    std::set<std::string> maps;
    for (const ReportRun* r : rs) {
      for (const auto& kv : r->series) maps.insert(kv.first);
    }
    for (const std::string& map : maps) {
      for (const char* metric : {"precision_free", "recall_occupied", "iou_occupied"}) {
        std::vector<double> v;
        for (const ReportRun* r : rs) {
          const auto m = r->series.find(map);
          if (m == r->series.end()) continue;
          const auto x = m->second.find(metric);
          if (x != m->second.end()) v.push_back(finalValue(x->second));
        }
        s.final_metrics[map][metric] = meanConfidence95(v);
      }
    }
    // The median run by final coverage (lower median for an even count).
    std::vector<std::pair<double, std::string>> ranked;
    for (const ReportRun* r : rs) {
      ranked.emplace_back(r->coverage.empty() ? -1.0 : r->coverage.back().second, r->id);
    }
    std::sort(ranked.begin(), ranked.end());
    s.median_run = ranked[(ranked.size() - 1) / 2].second;
    out.push_back(std::move(s));
  }
  // Improvement over the conventional planner (same variant, if any).
  for (GroupStats& s : out) {
    const size_t slash = s.group.find('/');
    const std::string ref = "conventional+conventional" +
                            (slash == std::string::npos ? std::string() : s.group.substr(slash));
    s.improvement_pct = s.half_improvement_pct = kNaN;
    for (const GroupStats& r : out) {
      if (r.group == ref && r.final_coverage.mean > 0) {
        s.improvement_pct = 100.0 * (s.final_coverage.mean / r.final_coverage.mean - 1.0);
      }
      if (r.group == ref && r.half_coverage.mean > 0) {
        s.half_improvement_pct = 100.0 * (s.half_coverage.mean / r.half_coverage.mean - 1.0);
      }
    }
  }
  return out;
}

namespace {

const std::vector<std::pair<double, double>>* coverageSeries(const ReportRun& r, const std::string& map) {
  for (const std::string& m : {map, std::string("measured")}) {
    const auto a = r.series.find(m);
    if (a == r.series.end()) continue;
    const auto b = a->second.find("coverage");
    if (b != a->second.end()) return &b->second;
  }
  return nullptr;
}

double lastAtOrBefore(const std::vector<std::pair<double, double>>& s, double time_s) {
  double c = kNaN;
  for (const auto& [t, v] : s) {
    if (t <= time_s + 1e-9) c = v;
  }
  return c;
}

// trajectory.csv's time and position columns; empty if the record does not hold one (a study's
// committed results keep no trajectories).
std::vector<std::pair<double, Vec3dPlain>> readTrajectory(const std::filesystem::path& file) {
  std::vector<std::pair<double, Vec3dPlain>> out;
  if (!std::filesystem::exists(file)) return out;
  std::istringstream in(readFile(file));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    double t, x, y, z;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &y, &z) == 4) {
      out.emplace_back(t, Vec3dPlain{x, y, z});
    }
  }
  return out;
}

}  // namespace

ExperimentComparison loadComparison(const std::filesystem::path& sweep_dir) {
  const nlohmann::json j = readJson(sweep_dir / "sweep.json");
  ExperimentComparison c;
  if (!j.contains("comparison")) return c;
  const std::string file = (sweep_dir / "sweep.json").string();
  try {
    const auto& k = j.at("comparison");
    c.baseline_approach = k.at("baseline").at("approach");
    c.baseline_gain_set = k.at("baseline").at("gain_set");
    c.times_s = k.at("times_s").get<std::vector<double>>();
    c.resamples = k.at("resamples");
    c.seed = k.at("seed");
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file + ": comparison: " + e.what());
  }
  return c;
}

std::vector<ReportRun> loadBaselineRuns(const std::filesystem::path& sweep_dir,
                                        const ExperimentComparison& c) {
  std::vector<ReportRun> out;
  std::set<std::pair<std::string, uint64_t>> seen;
  const std::string name =
      std::filesystem::absolute(sweep_dir).lexically_normal().filename().string();
  for (ReportRun& r : loadSweepRuns(sweep_dir)) {
    if (r.approach != c.baseline_approach || r.gain_set != c.baseline_gain_set) continue;
    if (!seen.insert({r.scene, r.seed}).second) {
      throw std::invalid_argument((sweep_dir / "sweep.json").string() + ": more than one run of " +
                                  c.baselineGroup() + " on " + r.scene + " seed " +
                                  std::to_string(r.seed) +
                                  " (several variants): which is the baseline is not said");
    }
    r.reference = true;
    r.group = c.baselineGroup() + " (" + name + ")";
    out.push_back(std::move(r));
  }
  if (out.empty()) {
    throw std::invalid_argument((sweep_dir / "sweep.json").string() + ": no finished run of " +
                                c.baselineGroup() + " to pair with");
  }
  return out;
}

std::vector<PairedComparison> pairedStatistics(const std::vector<ReportRun>& runs,
                                               const ExperimentComparison& c) {
  std::vector<PairedComparison> out;
  if (!c.declared()) return out;
  // The scene's ceiling: the largest final measured coverage of any run on it.
  std::map<std::string, double> ceiling;
  for (const ReportRun& r : runs) {
    if (!r.coverage.empty()) ceiling[r.scene] = std::max(ceiling[r.scene], r.coverage.back().second);
  }
  // With reference runs (another sweep's baseline) those alone are the baseline, and every
  // variant of this sweep pairs with them by scene and seed; otherwise a pair shares its variant.
  const bool external =
      std::any_of(runs.begin(), runs.end(), [](const ReportRun& r) { return r.reference; });
  auto key = [external](const ReportRun& r) {
    return (external ? std::string() : r.variant) + "|" + r.scene + "|" + std::to_string(r.seed);
  };
  auto isBaseline = [&](const ReportRun& r) {
    return r.approach == c.baseline_approach && r.gain_set == c.baseline_gain_set &&
           r.reference == external;
  };
  std::map<std::string, const ReportRun*> baseline;
  for (const ReportRun& r : runs) {
    if (isBaseline(r)) baseline[key(r)] = &r;
  }
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::pair<const ReportRun*, const ReportRun*>>> pairs;
  for (const ReportRun& r : runs) {
    if (isBaseline(r) || r.reference) continue;
    const auto b = baseline.find(key(r));
    if (b == baseline.end()) continue;
    if (!pairs.count(r.group)) order.push_back(r.group);
    pairs[r.group].emplace_back(&r, b->second);
  }
  // Metric extractors: value of one run.
  struct Extractor {
    std::string name, map;
    bool lower_is_better;
    std::function<double(const ReportRun&)> value;
  };
  std::vector<Extractor> extractors;
  // A run stopped early (a collision under the stop policy) keeps the map it had: its curve
  // is held at its last value to the end of the longest run, so that times, areas and
  // coverage at later times compare the same span.
  const double longest = longestRun(runs);
  std::map<std::pair<const ReportRun*, std::string>, std::vector<std::pair<double, double>>> held;
  for (const ReportRun& r : runs) {
    for (const std::string map : {"measured", "completed"}) {
      const auto* s = coverageSeries(r, map);
      if (!s) continue;
      std::vector<std::pair<double, double>> h = *s;
      if (!h.empty() && h.back().first < longest - 1e-6) h.emplace_back(longest, h.back().second);
      held[{&r, map}] = std::move(h);
    }
  }
  for (const std::string map : {"measured", "completed"}) {
    auto curve = [map, &held](const ReportRun& r) -> const std::vector<std::pair<double, double>>* {
      const auto it = held.find({&r, map});
      return it == held.end() ? nullptr : &it->second;
    };
    for (double t : c.times_s) {
      extractors.push_back({"coverage at " + fixed(t, 0) + " s", map, false, [=](const ReportRun& r) {
                              const auto* s = curve(r);
                              return s ? lastAtOrBefore(*s, t) : kNaN;
                            }});
    }
    extractors.push_back({"mean coverage (AUC)", map, false, [=](const ReportRun& r) {
                            const auto* s = curve(r);
                            return s ? coverageAuc(*s) : kNaN;
                          }});
    extractors.push_back({"AUC first " + fixed(kEarlyWindowS, 0) + " s", map, false,
                          [=](const ReportRun& r) {
                            const auto* s = curve(r);
                            return s ? coverageAuc(*s, kEarlyWindowS) : kNaN;
                          }});
    for (double f : {0.5, 0.75, 0.9}) {
      extractors.push_back({"time to " + fixed(100 * f, 0) + " %", map, true, [=](const ReportRun& r) {
                              const auto* s = curve(r);
                              return s ? foresight::timeToCoverage(*s, f) : kNaN;
                            }});
    }
    extractors.push_back({"time to 75 % of the ceiling", map, true, [=, &ceiling](const ReportRun& r) {
                            const auto* s = curve(r);
                            return s ? foresight::timeToCoverage(*s, 0.75 * ceiling.at(r.scene)) : kNaN;
                          }});
  }
  using Pairs = std::vector<std::pair<const ReportRun*, const ReportRun*>>;
  auto compare = [&](const std::string& g, const Pairs& ps, const std::string& subset) {
    PairedComparison pc;
    pc.group = g;
    pc.baseline = ps.empty() ? c.baselineGroup() : ps.front().second->group;
    pc.subset = subset;
    pc.pairs = int(ps.size());
    for (const auto& [a, b] : ps) {
      pc.collisions_group += a->collisions;
      pc.collisions_baseline += b->collisions;
    }
    for (const Extractor& x : extractors) {
      PairedMetric m;
      m.name = x.name;
      m.map = x.map;
      m.lower_is_better = x.lower_is_better;
      m.pairs_total = int(ps.size());
      std::vector<double> gv, bv;
      for (const auto& [a, b] : ps) {
        const double va = x.value(*a), vb = x.value(*b);
        if (std::isfinite(va) && std::isfinite(vb)) gv.push_back(va), bv.push_back(vb);
      }
      m.pairs = int(gv.size());
      auto stats = [&](const std::vector<size_t>& idx, double* diff, double* rel) {
        double sg = 0, sb = 0;
        for (size_t i : idx) sg += gv[i], sb += bv[i];
        const double n = double(idx.size());
        *diff = (sg - sb) / n;
        *rel = sb != 0 ? 100.0 * (x.lower_is_better ? 1.0 - sg / sb : sg / sb - 1.0) : kNaN;
      };
      if (m.pairs == 0) {
        m.baseline_mean = m.group_mean = m.diff_mean = m.diff_low = m.diff_high = kNaN;
        m.relative_pct = m.relative_low = m.relative_high = kNaN;
        pc.metrics.push_back(m);
        continue;
      }
      std::vector<size_t> all(gv.size());
      for (size_t i = 0; i < all.size(); ++i) all[i] = i;
      stats(all, &m.diff_mean, &m.relative_pct);
      double sg = 0, sb = 0;
      for (size_t i = 0; i < gv.size(); ++i) sg += gv[i], sb += bv[i];
      m.group_mean = sg / gv.size();
      m.baseline_mean = sb / bv.size();
      // Seeded percentile bootstrap over pairs (the same resamples for every metric of a group).
      uint64_t name_hash = 1469598103934665603ull;  // FNV-1a of the group name: the same
      for (unsigned char ch : g) name_hash = (name_hash ^ ch) * 1099511628211ull;  // everywhere
      Rng rng(hash64(c.seed, name_hash));
      std::vector<double> diffs, rels;
      std::vector<size_t> idx(gv.size());
      for (int k = 0; k < c.resamples; ++k) {
        for (size_t& i : idx) i = size_t(rng.next() % gv.size());
        double d, r;
        stats(idx, &d, &r);
        diffs.push_back(d);
        if (std::isfinite(r)) rels.push_back(r);
      }
      auto percentile = [](std::vector<double> v, double q) {
        if (v.empty()) return kNaN;
        std::sort(v.begin(), v.end());
        const double pos = q * double(v.size() - 1);
        const size_t lo = size_t(std::floor(pos));
        const size_t hi = std::min(v.size() - 1, lo + 1);
        return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
      };
      m.diff_low = percentile(diffs, 0.025);
      m.diff_high = percentile(diffs, 0.975);
      m.relative_low = percentile(rels, 0.025);
      m.relative_high = percentile(rels, 0.975);
      pc.metrics.push_back(m);
    }
    std::map<std::string, PairedComparison::SceneAuc> scenes;
    for (const auto& [a, b] : ps) {
      const auto ca = held.find({a, "measured"}), cb = held.find({b, "measured"});
      if (ca == held.end() || cb == held.end()) continue;
      const double va = coverageAuc(ca->second), vb = coverageAuc(cb->second);
      if (!std::isfinite(va) || !std::isfinite(vb)) continue;
      PairedComparison::SceneAuc& s = scenes[a->scene];
      s.scene = a->scene;
      ++s.pairs;
      s.group_mean += va;  // sums until divided below
      s.baseline_mean += vb;
      if (va > vb) ++s.ahead;
      if (va < vb) ++s.behind;
    }
    for (auto& [name, s] : scenes) {
      s.group_mean /= s.pairs;
      s.baseline_mean /= s.pairs;
      s.relative_pct = s.baseline_mean != 0 ? 100.0 * (s.group_mean / s.baseline_mean - 1.0) : kNaN;
      pc.by_scene.push_back(s);
    }
    for (const auto& [a, b] : ps) {
      const auto ta = readTrajectory(a->dir / "trajectory.csv");
      const auto tb = readTrajectory(b->dir / "trajectory.csv");
      double when = kNaN;
      for (size_t i = 0; i < std::min(ta.size(), tb.size()); ++i) {
        const Vec3dPlain& p = ta[i].second;
        const Vec3dPlain& q = tb[i].second;
        const double d2 = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z);
        if (d2 > 0.01) {
          when = ta[i].first;
          break;
        }
      }
      pc.divergence_s.push_back(when);
    }
    return pc;
  };
  for (const std::string& g : order) {
    const Pairs& ps = pairs[g];
    out.push_back(compare(g, ps, "all"));
    // The same statistics without the pairs where either run collided: a run stopped by a
    // collision holds its coverage, so one collision can carry a group's mean by itself.
    Pairs clean;
    for (const auto& ab : ps) {
      if (ab.first->collisions == 0 && ab.second->collisions == 0) clean.push_back(ab);
    }
    if (clean.size() < ps.size() && clean.size() >= 2) {
      out.push_back(compare(g, clean, "neither_collided"));
    }
  }
  return out;
}

std::string writeReport(const std::filesystem::path& sweep_dir, const std::filesystem::path& out_dir,
                        const ReportOptions& options) {
  std::vector<ReportRun> runs = loadSweepRuns(sweep_dir);
  if (runs.empty()) {
    throw std::invalid_argument((sweep_dir / "sweep.json").string() +
                                ": no finished episode to report on");
  }
  ExperimentComparison comparison = loadComparison(sweep_dir);
  const bool external = !options.baseline_from.empty();
  // Where this sweep declares no comparison, the baseline's sweep's declaration (its times).
  const bool theirs = external && !comparison.declared();
  if (theirs) comparison = loadComparison(options.baseline_from);
  if (!options.baseline_approach.empty()) {
    comparison.baseline_approach = options.baseline_approach;
    comparison.baseline_gain_set = options.baseline_gain_set;
  }
  if (external && !comparison.declared()) {
    throw std::invalid_argument(
        "--baseline-from: neither " + (sweep_dir / "sweep.json").string() + " nor " +
        (options.baseline_from / "sweep.json").string() +
        " declares a comparison: name the baseline group with --baseline");
  }
  const size_t own_runs = runs.size();
  if (external) {
    for (ReportRun& r : loadBaselineRuns(options.baseline_from, comparison)) {
      runs.push_back(std::move(r));
    }
  }
  ensureDirectory(out_dir);
  const std::vector<GroupStats> groups = groupStatistics(runs);
  const double longest = longestRun(runs);
  std::map<std::string, std::vector<const ReportRun*>> by;
  for (const ReportRun& r : runs) by[r.group].push_back(&r);

  std::ostringstream md;
  md << "# Sweep report: " << sweep_dir.filename().string() << "\n\n" << own_runs
     << " finished episodes";
  if (external) {
    md << ", and " << runs.size() - own_runs
       << (runs.size() - own_runs == 1 ? " baseline run of " : " baseline runs of ")
       << comparison.baselineGroup()
       << " read from " << options.baseline_from.string() << " (not flown by this sweep)";
  }
  md << "; mean ± 95 % confidence half-width (Student t) over runs (scenes × seeds).\n\n";
  md << "## Exploration (measured map)\n\n| group | runs | coverage at " << fixed(longest / 4, 0)
     << " s | coverage at " << fixed(longest / 2, 0) << " s | vs conventional | coverage at end | "
        "vs conventional | collisions (total / runs with any) | time to 50 % (s) | time to 90 % "
        "(s) | path length (m) | time to 75 % (s) | mean coverage (AUC) | AUC first "
     << fixed(kEarlyWindowS, 0)
     << " s | longest stall below 90 % (s) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream csv;
  csv << "group,runs,coverage_quarter_mean,coverage_quarter_ci95,coverage_half_mean,"
         "coverage_half_ci95,half_improvement_pct,coverage_mean,coverage_ci95,improvement_pct,"
         "collisions_total,runs_with_collision,time_to_50_mean,time_to_50_runs,time_to_90_mean,"
         "time_to_90_runs,path_length_mean,path_length_ci95,median_run,time_to_75_mean,"
         "time_to_75_runs,auc_mean,auc_ci95,auc_early_mean,auc_early_ci95,longest_stall_mean\n";
  auto pct = [](double v) {
    return std::isnan(v) ? std::string("–") : (v >= 0 ? "+" : "") + fixed(v, 1) + " %";
  };
  for (const GroupStats& g : groups) {
    md << "| " << g.group << " | " << g.runs << " | " << meanCi(g.quarter_coverage, 1, 100)
       << " % | " << meanCi(g.half_coverage, 1, 100) << " % | " << pct(g.half_improvement_pct)
       << " | " << meanCi(g.final_coverage, 1, 100) << " % | " << pct(g.improvement_pct) << " | "
       << g.collisions_total << " / " << g.runs_with_collision << " | "
       << meanCi(g.time_to_50, 0) << " (" << g.time_to_50.n << ") | " << meanCi(g.time_to_90, 0)
       << " (" << g.time_to_90.n << ") | " << meanCi(g.path_length_m, 1) << " | "
       << meanCi(g.time_to_75, 0) << " (" << g.time_to_75.n << ") | " << meanCi(g.auc, 1, 100)
       << " % | " << meanCi(g.auc_early, 1, 100) << " % | " << meanCi(g.longest_stall_s, 0)
       << " |\n";
    csv << g.group << ',' << g.runs << ',' << fixed(g.quarter_coverage.mean, 6) << ','
        << fixed(g.quarter_coverage.half_width, 6) << ',' << fixed(g.half_coverage.mean, 6) << ','
        << fixed(g.half_coverage.half_width, 6) << ',' << fixed(g.half_improvement_pct, 3) << ','
        << fixed(g.final_coverage.mean, 6) << ',' << fixed(g.final_coverage.half_width, 6) << ','
        << fixed(g.improvement_pct, 3) << ',' << g.collisions_total << ',' << g.runs_with_collision << ',' << fixed(g.time_to_50.mean, 3)
        << ',' << g.time_to_50.n << ',' << fixed(g.time_to_90.mean, 3) << ',' << g.time_to_90.n
        << ',' << fixed(g.path_length_m.mean, 3) << ',' << fixed(g.path_length_m.half_width, 3)
        << ',' << g.median_run << ',' << fixed(g.time_to_75.mean, 3) << ',' << g.time_to_75.n
        << ',' << fixed(g.auc.mean, 6) << ',' << fixed(g.auc.half_width, 6) << ','
        << fixed(g.auc_early.mean, 6) << ',' << fixed(g.auc_early.half_width, 6) << ','
        << fixed(g.longest_stall_s.mean, 3) << '\n';
  }
  md << "\nCoverage of the explorable space by the measured map; \"vs conventional\" is the "
        "relative difference of the mean to the conventional planner's. Times to 50/90 % are "
        "over the runs that reached them (count in brackets), at the resolution of the "
        "episodes' evaluation period.\n\n## Map quality at the end (%)\n\n| group | map | precision of free | "
        "recall of occupied | IoU of occupied |\n|---|---|---|---|---|\n";
  for (const GroupStats& g : groups) {
    for (const auto& [map, metrics] : g.final_metrics) {
      md << "| " << g.group << " | " << map << " | " << meanCi(metrics.at("precision_free"), 1, 100)
         << " | " << meanCi(metrics.at("recall_occupied"), 1, 100) << " | "
         << meanCi(metrics.at("iou_occupied"), 1, 100) << " |\n";
    }
  }
  writeFileAtomic(out_dir / "groups.csv", csv.str());

  // What the completion decided: per group, over its runs' explore decisions.
  bool any_instrumented = false;
  for (const ReportRun& r : runs) any_instrumented |= r.instrumentation.explore_decisions > 0;
  if (any_instrumented) {
    md << "\n## What the completion decided (instrumentation)\n\nOver every explore decision of "
          "the group's runs: the completion terms' mean share of the chosen branch's value, and "
          "which branch the conventional gain would have chosen on the same tree — the same one, "
          "another with the same first segment (the same flight until the next decision), another "
          "first segment, or none it would fly. The `scx` gain is made of completion terms only "
          "(predicted occupied and free voxels), so its share is 100 % by construction; the "
          "counterfactual columns are what tell its groups apart.\n\n| group | runs | explore decisions | "
          "completion share of the value | conventional: same branch | same first segment | "
          "another first segment | would not fly |\n|---|---|---|---|---|---|---|---|\n";
    for (const GroupStats& g : groups) {
      ReportRun::Instrumentation t;
      int instrumented = 0;
      for (const ReportRun* r : by[g.group]) {
        const ReportRun::Instrumentation& in = r->instrumentation;
        if (in.explore_decisions == 0) continue;
        ++instrumented;
        t.explore_decisions += in.explore_decisions;
        t.same += in.same;
        t.same_start += in.same_start;
        t.other += in.other;
        t.would_not_fly += in.would_not_fly;
        t.completion_share_sum += in.completion_share_sum;
      }
      if (t.explore_decisions == 0) continue;
      const double n = t.explore_decisions;
      auto share = [n](int k) { return fixed(100.0 * k / n, 1) + " %"; };
      md << "| " << g.group << " | " << instrumented << " | " << t.explore_decisions << " | "
         << fixed(100.0 * t.completion_share_sum / n, 1) << " % | " << share(t.same) << " | "
         << share(t.same_start) << " | " << share(t.other) << " | " << share(t.would_not_fly)
         << " |\n";
    }
  }

  // What the completion could see: how much of the unknown space had a prediction over time.
  // The scx gain (unknown weight 0, SC-Explorer's configuration) values nothing else.
  {
    const std::vector<double> fractions = {1.0 / 30, 1.0 / 15, 1.0 / 6, 1.0 / 3, 2.0 / 3, 1.0};
    std::ostringstream rows;
    for (const GroupStats& g : groups) {
      std::vector<MeanCi> at;
      bool any = false;
      for (double f : fractions) {
        std::vector<double> v;
        for (const ReportRun* r : by[g.group]) {
          const double x = predictedShareOfUnknown(*r, f * longest);
          if (std::isfinite(x)) v.push_back(x);
        }
        any |= !v.empty();
        at.push_back(meanConfidence95(v));
      }
      if (!any) continue;
      rows << "| " << g.group << " | " << at.front().n;
      for (const MeanCi& m : at) rows << " | " << meanCi(m, 1, 100) << (m.n ? " %" : "");
      rows << " |\n";
    }
    if (!rows.str().empty()) {
      md << "\n## What the completion could see (predicted share of the unknown)\n\nPer run, at "
            "its last evaluation at or before each time: the share of the measured map's unknown "
            "explorable voxels that the predicted map covers (metrics.csv, `predicted_unmeasured` "
            "rows, observed fraction); mean ± 95 % over the runs (runs: those with a sample at the "
            "first time). With the `scx` gain's unknown weight 0 (SC-Explorer's configuration, "
            "DESIGN.md's default) this is all of the unknown space the gain can value; the rest "
            "is worth nothing to it.\n\n| group | runs";
      for (double f : fractions) md << " | at " << fixed(f * longest, 0) << " s";
      md << " |\n|---|---";
      for (size_t k = 0; k < fractions.size(); ++k) md << "|---";
      md << "|\n" << rows.str();
    }
  }

  // How the vehicle flew its references: the camera looks along the flown yaw, the planner
  // scored the reference's; a run whose yaw lags far shows the planner's views were not taken.
  bool any_tracked = false;
  for (const ReportRun& r : runs) any_tracked |= r.tracking.recorded;
  if (any_tracked) {
    md << "\n## How the vehicle flew its references (tracking)\n\nPer run, over its camera "
          "frames: the yaw error (the camera's heading against the one the planner scored) and "
          "the position error against the reference, at the 95th percentile and at most; here the "
          "median of the runs' 95th percentiles and the largest of their maxima. Runs recorded "
          "before the records held the reference are counted apart.\n\n| group | runs with "
          "tracking | yaw error p95 (median of runs) | yaw error (max) | position error p95 "
          "(median of runs) | position error (max) | runs without |\n|---|---|---|---|---|---|---|\n";
    for (const GroupStats& g : groups) {
      std::vector<double> yaw95, pos95;
      double yaw_max = 0, pos_max = 0;
      int without = 0;
      for (const ReportRun* r : by[g.group]) {
        if (!r->tracking.recorded) {
          ++without;
          continue;
        }
        yaw95.push_back(r->tracking.yaw_p95_deg);
        pos95.push_back(r->tracking.position_p95_m);
        yaw_max = std::max(yaw_max, r->tracking.yaw_max_deg);
        pos_max = std::max(pos_max, r->tracking.position_max_m);
      }
      auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        const size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
      };
      md << "| " << g.group << " | " << yaw95.size() << " | ";
      if (yaw95.empty()) {
        md << "– | – | – | – | " << without << " |\n";
        continue;
      }
      md << fixed(median(yaw95), 1) << "° | " << fixed(yaw_max, 1) << "° | "
         << fixed(median(pos95), 3) << " m | " << fixed(pos_max, 3) << " m | " << without << " |\n";
    }
  }

  // Paired comparison against the declared baseline (declared in the experiment file), or the
  // one named on the command line, or another sweep's runs of it.
  const std::vector<PairedComparison> paired = pairedStatistics(runs, comparison);
  if (comparison.declared()) {
    md << "\n## Paired comparison with " << comparison.baselineGroup();
    if (external) md << " from " << options.baseline_from.string();
    md << (!options.baseline_approach.empty() ? " (named by --baseline)"
           : theirs                           ? " (as that sweep declared it)"
                                              : " (declared before the run)")
       << "\n\nPer pair ("
       << (external ? "same scene and seed; every variant of this sweep against the same baseline runs"
                    : "same variant, scene and seed")
       << "): the group's value minus the baseline's; mean and 95 % percentile bootstrap interval ("
       << comparison.resamples << " resamples of the pairs, seed " << comparison.seed
       << "). Relative: change of the means (for times, % sooner). Pairs: those where both "
          "values exist (a time is missing where a run never reached that coverage). A run "
          "stopped by a collision keeps its last coverage to the end of the longest run.\n\n";
    std::ostringstream scsv;
    scsv << "group,baseline,subset,scene,pairs,baseline_auc,group_auc,relative_pct,ahead,behind\n";
    std::ostringstream pcsv;
    pcsv << "group,baseline,map,metric,pairs,pairs_total,baseline_mean,group_mean,diff_mean,"
            "diff_low,diff_high,relative_pct,relative_low,relative_high,subset\n";
    for (const PairedComparison& pc : paired) {
      std::vector<double> div;
      for (double d : pc.divergence_s) {
        if (std::isfinite(d)) div.push_back(d);
      }
      std::sort(div.begin(), div.end());
      md << "### " << pc.group << " vs " << pc.baseline
         << (pc.subset == "neither_collided" ? ", only the pairs where neither run collided" : "")
         << "\n\n" << pc.pairs
         << (pc.pairs == 1 ? " pair" : " pairs") << "; collisions " << pc.collisions_group << " (group) vs " << pc.collisions_baseline
         << " (baseline)";
      if (!div.empty()) {
        md << "; trajectories diverge (> 0.1 m apart) after " << fixed(div[div.size() / 2], 1)
           << " s (median of " << div.size() << (div.size() == 1 ? " pair" : " pairs") << "; range " << fixed(div.front(), 1) << "–"
           << fixed(div.back(), 1) << " s)";
      }
      md << ".\n\n| map | metric | pairs | baseline | group | difference [95 % CI] | relative [95 % CI] |\n"
            "|---|---|---|---|---|---|---|\n";
      for (const PairedMetric& m : pc.metrics) {
        const bool time = m.lower_is_better;
        const int digits = time ? 1 : 4;
        md << "| " << m.map << " | " << m.name << " | " << m.pairs << "/" << m.pairs_total << " | "
           << fixed(m.baseline_mean, digits) << " | " << fixed(m.group_mean, digits) << " | "
           << fixed(m.diff_mean, digits) << " [" << fixed(m.diff_low, digits) << ", "
           << fixed(m.diff_high, digits) << "] | " << fixed(m.relative_pct, 1) << " % "
           << (time ? "sooner " : "") << "[" << fixed(m.relative_low, 1) << ", "
           << fixed(m.relative_high, 1) << "] |\n";
        pcsv << pc.group << ',' << pc.baseline << ',' << m.map << ',' << m.name << ',' << m.pairs
             << ',' << m.pairs_total << ',' << fixed(m.baseline_mean) << ',' << fixed(m.group_mean)
             << ',' << fixed(m.diff_mean) << ',' << fixed(m.diff_low) << ',' << fixed(m.diff_high)
             << ',' << fixed(m.relative_pct) << ',' << fixed(m.relative_low) << ','
             << fixed(m.relative_high) << ',' << pc.subset << '\n';
      }
      if (pc.by_scene.size() > 1) {
        md << "\nBy scene, the measured map's mean coverage (AUC): relative change of the means, "
              "and the pairs in which the group was ahead of / behind its baseline.\n\n"
              "| scene | pairs | baseline | group | relative | ahead / behind |\n|---|---|---|---|---|---|\n";
        for (const PairedComparison::SceneAuc& sc : pc.by_scene) {
          scsv << pc.group << ',' << pc.baseline << ',' << pc.subset << ',' << sc.scene << ','
               << sc.pairs << ',' << fixed(sc.baseline_mean) << ',' << fixed(sc.group_mean) << ','
               << fixed(sc.relative_pct) << ',' << sc.ahead << ',' << sc.behind << '\n';
          md << "| " << sc.scene << " | " << sc.pairs << " | " << fixed(sc.baseline_mean, 4) << " | "
             << fixed(sc.group_mean, 4) << " | " << (sc.relative_pct >= 0 ? "+" : "")
             << fixed(sc.relative_pct, 1) << " % | " << sc.ahead << " / " << sc.behind << " |\n";
        }
      }
      md << "\n";
    }
    writeFileAtomic(out_dir / "paired.csv", pcsv.str());
    writeFileAtomic(out_dir / "paired_by_scene.csv", scsv.str());
  }

  // Coverage over time with bands; map quality over time; collisions per group.
  std::ostringstream cot;
  cot << "group,time_s,runs,coverage_mean,coverage_low,coverage_high\n";
  PlotPanel coverage{"Coverage of the measured map (mean, 95 % CI)", "time [s]", "coverage", {}, 0.0, 1.0, {}};
  for (const GroupStats& g : groups) {
    const TimeSeriesStats s = overTime(by[g.group], [](const ReportRun& r) { return &r.coverage; });
    coverage.series.push_back({g.group, s.t, s.mean, s.low, s.high, false});
    for (size_t i = 0; i < s.t.size(); ++i) {
      cot << g.group << ',' << fixed(s.t[i], 3) << ',' << by[g.group].size() << ','
          << fixed(s.mean[i], 6) << ',' << fixed(s.low[i], 6) << ',' << fixed(s.high[i], 6) << '\n';
    }
  }
  writeFileAtomic(out_dir / "coverage_over_time.csv", cot.str());
  writePlotPng(out_dir / "coverage.png", {coverage}, 1, 1000, 650);

  std::vector<PlotPanel> quality;
  for (const char* map : {"measured", "predicted", "traversability"}) {
    for (const auto& [metric, title] : std::vector<std::pair<std::string, std::string>>{
             {"precision_free", "precision of free"},
             {"recall_occupied", "recall of occupied"},
             {"iou_occupied", "IoU of occupied"}}) {
      PlotPanel p{std::string(map) + " map: " + title, "time [s]", title, {}, 0.0, 1.0, {}};
      for (const GroupStats& g : groups) {
        if (!g.final_metrics.count(map)) continue;
        const std::string m = metric;
        const std::string mapname = map;
        const TimeSeriesStats s =
            overTime(by[g.group], [&](const ReportRun& r) -> const std::vector<std::pair<double, double>>* {
              const auto a = r.series.find(mapname);
              if (a == r.series.end()) return nullptr;
              const auto b = a->second.find(m);
              return b == a->second.end() ? nullptr : &b->second;
            });
        p.series.push_back({g.group, s.t, s.mean, s.low, s.high, false});
      }
      if (!p.series.empty()) quality.push_back(p);
    }
  }
  if (!quality.empty()) writePlotPng(out_dir / "map_quality.png", quality, 3, 1500, 420 * int((quality.size() + 2) / 3));
  PlotPanel col{"Collisions per group (total over runs)", "", "collisions", {}, 0.0, 0.0, {}};
  PlotSeries bars{"collisions", {}, {}, {}, {}, true};
  for (size_t i = 0; i < groups.size(); ++i) {
    col.x_labels.push_back(groups[i].group);
    bars.x.push_back(double(i));
    bars.y.push_back(groups[i].collisions_total);
  }
  col.series.push_back(bars);
  col.y_min = 0.0;
  col.y_max = std::max(1.0, double(*std::max_element(bars.y.begin(), bars.y.end())) * 1.2);
  writePlotPng(out_dir / "collisions.png", {col}, 1, 900, 500);

  // Snapshots: every group's median run, every scene once.
  ensureDirectory(out_dir / "snapshots");
  md << "\n## Snapshots (median run of each group by final coverage)\n\n";
  auto copy = [&](const std::filesystem::path& from, const std::string& name) {
    if (!std::filesystem::exists(from)) return false;
    writeFileAtomic(out_dir / "snapshots" / name, readFile(from));
    return true;
  };
  std::set<std::string> scenes;
  std::vector<std::tuple<std::string, std::string, std::string>> replays;  // group, run, link
  for (const GroupStats& g : groups) {
    const auto r = std::find_if(runs.begin(), runs.end(), [&](const ReportRun& x) {
      return x.id == g.median_run && x.group == g.group;  // a reference run may share an id
    });
    // File names from the group label: letters, digits, '-' and '_' ("a+b/v" → "a_b_v").
    std::string safe = g.group;
    for (char& ch : safe) {
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
    }
    md << "- " << g.group << ": run `" << g.median_run << "`";
    if (copy(r->dir / "snapshot_measured.png", safe + "_measured.png")) {
      md << ", [measured](snapshots/" << safe << "_measured.png)";
    }
    if (copy(r->dir / "snapshot_predicted.png", safe + "_predicted.png")) {
      md << ", [predicted](snapshots/" << safe << "_predicted.png)";
    }
    // Its 3D replay, where the record has the replay's voxels (records of this version; a
    // study's committed small files do not) and three.js is installed.
    if (std::filesystem::exists(r->dir / "replay_voxels.bin")) {
      try {
        writeReplayView(r->dir, out_dir / "replays" / safe);
        md << ", [3D replay](replays/" << safe << "/index.html)";
        replays.emplace_back(g.group, g.median_run, "replays/" + safe + "/index.html");
      } catch (const std::invalid_argument& e) {
        md << " (no replay: " << e.what() << ")";
      }
    }
    md << "\n";
  }
  if (!replays.empty()) {
    // A page that opens the replays from a browser (file://, like each replay).
    std::ostringstream html;
    html << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>Replays</title></head>"
            "<body style=\"font: 14px sans-serif\">\n<h1>Median run of each group</h1>\n<ul>\n";
    auto escape = [](const std::string& x) {
      std::string o;
      for (char c : x) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
      return o;
    };
    for (const auto& [group, run, link] : replays) {
      html << "<li><a href=\"" << escape(link) << "\">" << escape(group) << "</a> (" << escape(run) << ")</li>\n";
    }
    html << "</ul>\n</body></html>\n";
    writeFileAtomic(out_dir / "index.html", html.str());
    md << "\nReplays of these runs: [index.html](index.html).\n";
  }
  for (const ReportRun& r : runs) {
    if (scenes.insert(r.scene).second) {
      copy(r.dir / "snapshot_explorable.png", "scene_" + r.scene + ".png");
    }
  }
  for (const std::string& scene : scenes) {
    md << "- scene " << scene << " with its explorable space: [snapshots/scene_" << scene
       << ".png](snapshots/scene_" << scene << ".png)\n";
  }
  md << "\nPlots: [coverage](coverage.png), [map quality](map_quality.png), "
        "[collisions](collisions.png); tables: groups.csv, coverage_over_time.csv.\n";
  writeFileAtomic(out_dir / "report.md", md.str());
  return md.str();
}

}  // namespace foresight
