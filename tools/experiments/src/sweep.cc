#include "foresight/experiments/sweep.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <map>
#include <stdexcept>
#include <tuple>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foresight/common/atomic_file.h"
#include "foresight/experiments/process_pool.h"
#include "foresight/pipeline/config.h"
#include "sweep_internal.h"

namespace foresight {
namespace sweep_detail {

std::string lastLine(const std::filesystem::path& log) {
  std::string text;
  try {
    text = readFile(log);
  } catch (const std::runtime_error&) {
    return "";
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const size_t nl = text.find_last_of('\n');
  std::string line = nl == std::string::npos ? text : text.substr(nl + 1);
  return line.substr(0, 300);
}

}  // namespace sweep_detail

namespace {

// A CSV file of the record: a header and rows of as many fields (`min_rows` of them at least).
bool completeCsv(const std::filesystem::path& file, size_t min_rows) {
  std::istringstream in(readFile(file));
  std::string line;
  if (!std::getline(in, line) || line.empty()) return false;
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  const auto width = fields(line);
  size_t rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || fields(line) != width) return false;
    ++rows;
  }
  return rows >= min_rows;
}

}  // namespace

namespace {

// Everything a kept record must hold, whatever its config.
bool completeRecordFiles(const std::filesystem::path& dir) {
  try {
    const auto j = nlohmann::json::parse(readFile(dir / "summary.json"));
    if (!(j.contains("outcome") && j["outcome"].is_string() && j.contains("coverage_over_time"))) {
      return false;
    }
    // The other small files a study keeps (scripts/export_study.sh) must be there and whole;
    // the summary is written last, but a record copied or pruned by hand may lack them.
    if (!nlohmann::json::parse(readFile(dir / "timing.json")).is_object()) return false;
    return readFile(dir / "config.yaml").size() > 0 && completeCsv(dir / "metrics.csv", 1) &&
           completeCsv(dir / "decisions.csv", 0) && completeCsv(dir / "collisions.csv", 0);
  } catch (const std::exception&) {
    return false;
  }
}

// `path` (absolute, under rebase.from) as the same path under rebase.to; other paths unchanged.
std::string rebased(const std::string& path, const RecordPathRebase& rebase) {
  const std::filesystem::path p(path);
  if (path.empty() || !p.is_absolute()) return path;
  const std::filesystem::path rel = p.lexically_normal().lexically_relative(rebase.from);
  if (rel.empty()) return path;
  return (rebase.to / rel).lexically_normal().string();
}

}  // namespace

std::vector<std::string> episodeCommand(const std::filesystem::path& foresight_exe,
                                        const std::filesystem::path& episode_dir, bool record_maps) {
  std::vector<std::string> argv = {foresight_exe.string(), "explore", "--config",
                                   (episode_dir / "episode.yaml").string(), "--out",
                                   episode_dir.string()};
  if (!record_maps) argv.push_back("--no-maps");
  return argv;
}

bool validEpisodeRecord(const std::filesystem::path& dir, const std::string& config_yaml,
                        const std::vector<RecordPathRebase>& rebases) {
  try {
    const std::string recorded = readFile(dir / "config.yaml");
    bool same = recorded == config_yaml;
    if (!same) {
      const ForesightConfig c = parseRecordedConfig(recorded, (dir / "config.yaml").string());
      // A record written before a config key existed has no line for it: read back, the key
      // takes the value it was introduced at, which keeps the behaviour from before the key
      // (its default then, the rule for every new key; parseRecordedConfig). Written out
      // again, the record's config is the episode's if nothing else differs, and the record
      // stays valid instead of running again.
      same = configToYaml(c) == config_yaml;
      for (size_t k = 0; k < rebases.size() && !same; ++k) {
        const RecordPathRebase& r = rebases[k];
        ForesightConfig moved = c;
        moved.ssc.network.weights = rebased(c.ssc.network.weights, r);
        moved.scene.file = rebased(c.scene.file, r);
        same = configToYaml(moved) == config_yaml;
      }
    }
    if (!same) return false;
  } catch (const std::exception&) {
    return false;
  }
  return completeRecordFiles(dir);
}

namespace {

// An episode's value of a selection field.
std::string selectionValue(const SweepEpisode& e, const std::string& field) {
  if (field == "variant") return e.variant;
  if (field == "group") return e.approach + "+" + e.gain_set;
  if (field == "scene") return e.scene;
  return std::to_string(e.seed);  // "seed"
}

constexpr const char* kSelectionFields[] = {"variant", "group", "scene", "seed"};

}  // namespace

bool EpisodeSelection::selects(const SweepEpisode& e) const {
  for (const auto& [field, accepted] : values) {
    if (std::find(accepted.begin(), accepted.end(), selectionValue(e, field)) == accepted.end()) {
      return false;
    }
  }
  return true;
}

EpisodeSelection parseEpisodeSelection(const ExperimentSpec& spec,
                                       const std::vector<std::string>& terms) {
  EpisodeSelection selection;
  if (terms.empty()) return selection;
  const std::vector<SweepEpisode> episodes = expandExperiment(spec);
  for (const std::string& term : terms) {
    const size_t eq = term.find('=');
    const std::string field = term.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : term.substr(eq + 1);
    const bool known_field = std::find_if(std::begin(kSelectionFields), std::end(kSelectionFields),
                                          [&](const char* f) { return field == f; }) !=
                             std::end(kSelectionFields);
    if (eq == std::string::npos || !known_field || value.empty()) {
      throw std::invalid_argument("--only '" + term +
                                  "': expected FIELD=VALUE with FIELD one of variant, group, "
                                  "scene, seed");
    }
    std::vector<std::string> allowed;  // the experiment's values of the field, in its order
    for (const SweepEpisode& e : episodes) {
      const std::string v = selectionValue(e, field);
      if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) allowed.push_back(v);
    }
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      std::string list;
      for (const std::string& v : allowed) list += (list.empty() ? "" : ", ") + v;
      throw std::invalid_argument("--only '" + term + "': " + spec.file.string() + " has no " +
                                  field + " '" + value + "'; its " + field + "s: " + list);
    }
    std::vector<std::string>& accepted = selection.values[field];
    if (std::find(accepted.begin(), accepted.end(), value) == accepted.end()) {
      accepted.push_back(value);
    }
    selection.terms.push_back(term);
  }
  return selection;
}

namespace sweep_detail {

SweepPlan planSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir, bool dry,
                    const EpisodeSelection& only) {
  SweepPlan plan;
  plan.out_dir = out_dir;
  plan.only_terms = only.terms;
  plan.episodes = expandExperiment(spec);
  // What earlier invocations on this folder recorded. A manifest that exists but does not
  // parse is an error: reading on would silently reset every count.
  std::map<std::string, SweepEpisodeStatus> previous;
  const std::filesystem::path manifest = out_dir / "sweep.json";
  if (std::filesystem::exists(manifest)) {
    try {
      const auto j = nlohmann::json::parse(readFile(manifest));
      plan.previous_backend = j.value("backend", "local");
      // Runs from other checkouts: their records name those checkouts' files.
      std::vector<std::string> files;
      if (j.contains("earlier_experiment_files")) {
        files = j["earlier_experiment_files"].get<std::vector<std::string>>();
      }
      files.push_back(j.value("experiment_file", ""));
      const std::filesystem::path to = spec.file.parent_path().lexically_normal();
      for (const std::string& f : files) {
        const std::filesystem::path from = std::filesystem::path(f).parent_path().lexically_normal();
        if (!from.is_absolute() || from == to ||
            std::find(plan.earlier_experiment_files.begin(), plan.earlier_experiment_files.end(),
                      f) != plan.earlier_experiment_files.end()) {
          continue;
        }
        plan.earlier_experiment_files.push_back(f);
        plan.rebases.push_back(RecordPathRebase{from, to});
      }
      for (const auto& e : j.at("episodes")) {
        SweepEpisodeStatus st;
        st.id = e.at("id");
        st.runs = e.at("runs").get<int>();
        st.status = e.value("status", "pending");
        st.reason = e.value("reason", "");
        st.wall_s = e.value("wall_s", 0.0);
        st.slurm_job = e.value("slurm_job", "");
        st.slurm_state = e.value("slurm_state", "");
        previous[st.id] = st;
      }
    } catch (const std::exception& e) {
      throw std::invalid_argument(manifest.string() + ": not a sweep manifest (" + e.what() +
                                  "); move it away to start the run counts afresh");
    }
  }

  if (!dry) {
    ensureDirectory(out_dir / "episodes");
    writeFileAtomic(out_dir / "experiment.yaml", readFile(spec.file));
  }

  SweepSummary& summary = plan.summary;
  summary.total = int(plan.episodes.size());
  plan.yaml.resize(plan.episodes.size());
  for (size_t i = 0; i < plan.episodes.size(); ++i) {
    const SweepEpisode& e = plan.episodes[i];
    plan.yaml[i] = configToYaml(e.config);
    SweepEpisodeStatus st;
    const auto prev = previous.find(e.id);
    if (prev != previous.end()) st = prev->second;
    st.id = e.id;
    if (st.status.empty()) st.status = "pending";
    const std::filesystem::path dir = out_dir / "episodes" / e.id;
    if (validEpisodeRecord(dir, plan.yaml[i], plan.rebases)) {
      st.status = "done";
      st.reason.clear();
      ++summary.done;
      ++summary.skipped;
    } else {
      if (st.status == "done") st.status = "pending";  // its record went away or broke
      if (!only.selects(e)) {
        plan.unselected.push_back(i);  // keeps its state; a later call without --only runs it
      } else {
        plan.pending.push_back(i);
        if (completeRecordFiles(dir)) plan.superseded.push_back(i);
      }
    }
    summary.episodes.push_back(st);
  }
  // Run pairs first: seed by seed, scene by scene, every variant and group of one (scene,
  // seed) before the next, so that an interrupted study holds complete pairs. The episode
  // list is group-major (expandExperiment): index = ((group·V + variant)·S + scene)·N + seed.
  const size_t N = spec.seeds.size(), S = spec.scenes.size(), V = spec.variants.size();
  auto key = [&](size_t i) {
    const size_t seed = i % N, scene = (i / N) % S, variant = (i / (N * S)) % V,
                 group = i / (N * S * V);
    return std::make_tuple(seed, scene, variant, group);
  };
  std::stable_sort(plan.pending.begin(), plan.pending.end(),
                   [&](size_t a, size_t b) { return key(a) < key(b); });
  summary.unselected = int(plan.unselected.size());
  return plan;
}

std::filesystem::path prepareEpisodeFolder(const std::filesystem::path& dir, const std::string& yaml) {
  std::filesystem::path moved;
  if (completeRecordFiles(dir)) {
    // A whole record for another config (the experiment changed since it ran): kept, not lost.
    const std::filesystem::path base = dir.parent_path().parent_path() / "superseded" / dir.filename();
    moved = base;
    for (int k = 2; std::filesystem::exists(moved); ++k) moved = base.string() + "." + std::to_string(k);
    ensureDirectory(moved.parent_path());
    std::filesystem::rename(dir, moved);
  } else {
    std::filesystem::remove_all(dir);  // a broken record, or a run cut short, is rerun afresh
  }
  ensureDirectory(dir);
  writeFileAtomic(dir / "episode.yaml", yaml);
  return moved;
}

std::vector<std::string> planNotes(const SweepPlan& plan) {
  std::vector<std::string> notes;
  if (!plan.rebases.empty() && plan.summary.skipped > 0) {
    std::string from;
    for (const RecordPathRebase& r : plan.rebases) from += (from.empty() ? "" : ", ") + r.from.string();
    notes.push_back("records written from other checkouts (" + from +
                    ") are read with their file paths as under " + plan.rebases[0].to.string());
  }
  if (!plan.superseded.empty()) {
    notes.push_back(std::to_string(plan.superseded.size()) +
                    " episodes hold complete records for another config (the experiment changed "
                    "since they ran); each is moved to superseded/<id> before it runs again:");
    for (size_t i : plan.superseded) notes.push_back("  " + plan.episodes[i].id);
  }
  return notes;
}

void writeManifest(const ExperimentSpec& spec, const SweepPlan& plan, const std::string& backend,
                   int jobs) {
  const SweepSummary& summary = plan.summary;
  nlohmann::ordered_json j;
  j["experiment"] = spec.name;
  j["experiment_file"] = spec.file.string();
  if (!plan.earlier_experiment_files.empty()) {
    j["earlier_experiment_files"] = plan.earlier_experiment_files;  // their records' paths
  }
  j["backend"] = backend;
  if (backend == "local") j["jobs"] = jobs;
  if (!plan.only_terms.empty()) {
    j["only"] = plan.only_terms;  // this call's selection (sweep --only)
    j["unselected"] = summary.unselected;
  }
  j["total"] = summary.total;
  j["done"] = summary.done;
  j["failed"] = summary.failed;
  if (backend == "slurm") {
    j["queued"] = summary.queued;
    j["running"] = summary.running;
  }
  if (spec.comparison.declared()) {
    const ExperimentComparison& c = spec.comparison;
    j["comparison"] = {{"baseline", {{"approach", c.baseline_approach},
                                     {"gain_set", c.baseline_gain_set}}},
                       {"times_s", c.times_s},
                       {"resamples", c.resamples},
                       {"seed", c.seed}};
  }
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (size_t i = 0; i < plan.episodes.size(); ++i) {
    const SweepEpisode& e = plan.episodes[i];
    const SweepEpisodeStatus& s = summary.episodes[i];
    nlohmann::ordered_json x = {{"id", e.id},          {"approach", e.approach},
                                {"gain_set", e.gain_set}, {"variant", e.variant},
                                {"scene", e.scene},    {"seed", e.seed},
                                {"status", s.status},  {"reason", s.reason},
                                {"wall_s", s.wall_s},  {"runs", s.runs},
                                {"folder", "episodes/" + e.id},
                                {"log", "episodes/" + e.id + "/log.txt"}};
    if (!s.slurm_job.empty()) {
      x["slurm_job"] = s.slurm_job;
      x["slurm_state"] = s.slurm_state;
    }
    list.push_back(x);
  }
  j["episodes"] = list;
  writeFileAtomic(plan.out_dir / "sweep.json", j.dump(2) + "\n");
}

std::string progressLine(const SweepSummary& s, size_t running, const std::string& extra,
                         double elapsed_s, int finished_now) {
  const int total = s.total;
  const int finished = s.done + s.failed;
  const int width = 30;
  const int filled = total ? width * finished / total : width;
  std::ostringstream line;
  line << "[" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), '-')
       << "] " << finished << "/" << total << " (" << s.failed << " failed, " << running
       << " running" << extra;
  if (s.unselected > 0) line << ", " << s.unselected << " not selected";
  line << "), " << formatDuration(elapsed_s) << " elapsed";
  const int left = total - finished - s.unselected;
  if (finished_now > 0 && left > 0) {
    line << ", ETA " << formatDuration(elapsed_s / finished_now * left);
  }
  return line.str();
}

}  // namespace sweep_detail

using namespace sweep_detail;

SweepSummary runSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir, int jobs,
                      const std::filesystem::path& foresight_exe,
                      const std::function<void(const std::string&)>& progress,
                      const EpisodeSelection& only) {
  if (jobs < 1) throw std::invalid_argument("--jobs: must be at least 1");
  SweepPlan plan = planSweep(spec, out_dir, /*dry=*/false, only);
  SweepSummary& summary = plan.summary;
  // Two back ends writing one folder would run an episode twice and interleave its record.
  if (plan.previous_backend == "slurm") {
    for (const SweepEpisodeStatus& st : summary.episodes) {
      if (st.status == "queued" || st.status == "running") {
        throw std::runtime_error(
            (out_dir / "sweep.json").string() + ": episode " + st.id + " is " + st.status +
            " on Slurm (task " + st.slurm_job + "); refresh with `foresight sweep ... --backend "
            "slurm --status`, or cancel the array (scancel) before running the sweep here");
      }
    }
  }
  for (size_t i : plan.pending) {
    summary.episodes[i].status = "pending";
    summary.episodes[i].reason.clear();
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  ProcessPool pool(jobs);
  int finished_now = 0;
  auto report = [&] {
    if (progress) progress(progressLine(summary, pool.running(), "", elapsed(), finished_now));
  };
  writeManifest(spec, plan, "local", jobs);
  if (progress) {
    for (const std::string& note : planNotes(plan)) progress(note);
  }
  if ((summary.skipped > 0 || summary.unselected > 0) && progress) {
    progress(std::to_string(summary.skipped) + " of " + std::to_string(summary.total) +
             " episodes already have valid records; " + std::to_string(plan.pending.size()) +
             " to run" +
             (summary.unselected > 0 ? ", " + std::to_string(summary.unselected) +
                                           " more not selected (--only)"
                                     : std::string()));
  }
  report();

  size_t next = 0;
  while (next < plan.pending.size() || pool.running() > 0) {
    bool spawned = false;
    while (next < plan.pending.size() && !pool.full()) {
      const size_t i = plan.pending[next++];
      const std::filesystem::path dir = out_dir / "episodes" / plan.episodes[i].id;
      const std::filesystem::path moved = prepareEpisodeFolder(dir, plan.yaml[i]);
      if (!moved.empty() && progress) {
        progress("episode " + plan.episodes[i].id + ": its record for another config moved to " +
                 moved.string());
      }
      pool.start(i, episodeCommand(foresight_exe, dir, spec.record_maps), dir / "log.txt",
                 spec.timeout_s);
      SweepEpisodeStatus& st = summary.episodes[i];
      ++st.runs;
      st.status = "running";
      st.slurm_job.clear();
      st.slurm_state.clear();
      spawned = true;
    }
    if (spawned) {
      writeManifest(spec, plan, "local", jobs);
      if (finished_now > 0) report();  // the refill: the line now counts the episodes started
    }
    const ProcessExit exit = pool.waitAny();
    const size_t i = exit.tag;
    SweepEpisodeStatus& st = summary.episodes[i];
    st.wall_s = exit.wall_s;
    const std::filesystem::path dir = out_dir / "episodes" / plan.episodes[i].id;
    if (exit.ok && validEpisodeRecord(dir, plan.yaml[i])) {
      st.status = "done";
      st.reason.clear();
      ++summary.done;
    } else {
      st.status = "failed";
      st.reason = exit.ok ? "exited 0 without a valid record" : exit.reason();
      const std::string last = lastLine(dir / "log.txt");
      if (!last.empty()) st.reason += ": " + last;
      ++summary.failed;
      if (progress) progress("episode " + plan.episodes[i].id + " failed (" + st.reason + ")");
    }
    ++finished_now;
    writeManifest(spec, plan, "local", jobs);
    if (next >= plan.pending.size()) report();  // nothing to refill: the line is final as is
  }
  return summary;
}

SweepPreview previewSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir,
                          const EpisodeSelection& only) {
  const SweepPlan plan = planSweep(spec, out_dir, /*dry=*/true, only);
  SweepPreview p;
  p.summary = plan.summary;
  for (size_t i : plan.pending) p.to_run.push_back(plan.episodes[i].id);
  for (size_t i : plan.superseded) p.superseded.push_back(plan.episodes[i].id);
  for (size_t i : plan.unselected) p.unselected.push_back(plan.episodes[i].id);
  for (const RecordPathRebase& r : plan.rebases) p.other_checkouts.push_back(r.from);
  return p;
}

}  // namespace foresight
