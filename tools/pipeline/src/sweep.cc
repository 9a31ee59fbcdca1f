#include "foresight/pipeline/sweep.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "foresight/common/atomic_file.h"
#include "foresight/mapping/map_views.h"
#include "foresight/planning/gain.h"
#include "foresight/scenes/house_generator.h"
#include "record_text.h"
#include "yaml_reader.h"

namespace foresight {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& field,
                       const std::string& what) {
  throw std::invalid_argument(file.string() + ": " + field + ": " + what);
}

YAML::Node loadYaml(const std::filesystem::path& file) {
  return internal::parseYaml(internal::readConfigText(file), file.string());
}

// Deep merge of mapping `src` over `dst` (both owned copies).
void merge(YAML::Node dst, const YAML::Node& src) {
  for (const auto& kv : src) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap() && dst[key] && dst[key].IsMap()) {
      merge(dst[key], kv.second);
    } else {
      dst[key] = YAML::Clone(kv.second);
    }
  }
}

// A relative ssc.weights or scene.file in a partial config is relative to the file it came from.
void absolutize(YAML::Node node, const std::filesystem::path& dir) {
  auto fix = [&](YAML::Node parent, const char* key) {
    if (!parent || !parent.IsMap() || !parent[key] || !parent[key].IsScalar()) return;
    parent[key] = internal::resolveAgainst(std::filesystem::absolute(dir),
                                           parent[key].as<std::string>());
  };
  if (!node.IsMap()) return;
  fix(node["ssc"], "weights");
  fix(node["scene"], "file");
}

std::vector<std::string> stringList(const YAML::Node& n, const std::filesystem::path& file,
                                    const std::string& field) {
  if (!n || !n.IsSequence() || n.size() == 0) fail(file, field, "expected a non-empty list");
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(file, field + "[" + std::to_string(i) + "]", "expected a name");
    out.push_back(n[i].as<std::string>());
  }
  return out;
}

template <typename T>
T scalar(const YAML::Node& n, const std::filesystem::path& file, const std::string& field) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(file, field, "got '" + (n.IsScalar() ? n.as<std::string>() : std::string("a non-scalar")) +
                          "', expected " + (std::is_same_v<T, double> ? "a number" : "an integer"));
  }
}

std::string episodeId(const SweepEpisode& e, bool with_variant) {
  std::string id = e.approach + "-" + e.gain_set + "-";
  if (with_variant) id += e.variant + "-";
  return id + e.scene + "-s" + std::to_string(e.seed);
}

std::string duration(double s) {
  const long t = std::lround(std::max(0.0, s));
  std::ostringstream o;
  if (t >= 3600) o << t / 3600 << "h";
  if (t >= 60) o << (t % 3600) / 60 << "m";
  o << t % 60 << "s";
  return o.str();
}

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

}  // namespace

std::string ExperimentScene::name() const {
  if (!file.empty()) return std::filesystem::path(file).filename().string();
  std::ostringstream s;
  s << preset << "_" << seed;
  if (size_scale != 1.0) s << "_x" << internal::fixed(size_scale, 2);
  return s.str();
}

ExperimentSpec loadExperiment(const std::filesystem::path& file) {
  const YAML::Node root = loadYaml(file);
  if (!root.IsMap()) fail(file, "(top level)", "expected a mapping");
  static const std::set<std::string> known = {
      "name",  "base_config", "config",   "approaches", "gain_sets", "groups",
      "scenes", "seeds",      "variants", "duration_s", "timeout_s"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) fail(file, key, "unknown key");
  }
  ExperimentSpec spec;
  spec.file = std::filesystem::absolute(file);
  const std::filesystem::path dir = spec.file.parent_path();
  spec.name = root["name"] ? root["name"].as<std::string>() : file.stem().string();

  YAML::Node base(YAML::NodeType::Map);
  if (root["base_config"]) {
    const std::filesystem::path b = dir / root["base_config"].as<std::string>();
    base = loadYaml(b);
    if (!base.IsMap()) fail(b, "(top level)", "expected a mapping");
    absolutize(base, b.parent_path());
  }
  if (root["config"]) {
    if (!root["config"].IsMap()) fail(file, "config", "expected a mapping (a partial config)");
    YAML::Node c = YAML::Clone(root["config"]);
    absolutize(c, dir);
    merge(base, c);
  }
  spec.base_yaml = YAML::Dump(base);

  if (root["groups"]) {
    if (root["approaches"] || root["gain_sets"]) {
      fail(file, "groups", "give either groups or approaches and gain_sets, not both");
    }
    const YAML::Node g = root["groups"];
    if (!g.IsSequence() || g.size() == 0) {
      fail(file, "groups", "expected a non-empty list of {approach, gain_set}");
    }
    for (size_t i = 0; i < g.size(); ++i) {
      const std::string f = "groups[" + std::to_string(i) + "]";
      if (!g[i].IsMap() || !g[i]["approach"] || !g[i]["gain_set"] || g[i].size() != 2) {
        fail(file, f, "expected {approach, gain_set}");
      }
      const std::string approach = g[i]["approach"].as<std::string>();
      const std::string gain = g[i]["gain_set"].as<std::string>();
      approachByName(approach, file.string() + ": " + f + ".approach");
      parseGainSet(gain, file.string() + ": " + f + ".gain_set");
      spec.groups.emplace_back(approach, gain);
    }
  } else {
    const auto approaches = stringList(root["approaches"], file, "approaches");
    const auto gains = stringList(root["gain_sets"], file, "gain_sets");
    for (size_t i = 0; i < approaches.size(); ++i) {
      approachByName(approaches[i], file.string() + ": approaches[" + std::to_string(i) + "]");
    }
    for (size_t i = 0; i < gains.size(); ++i) {
      parseGainSet(gains[i], file.string() + ": gain_sets[" + std::to_string(i) + "]");
    }
    for (const std::string& a : approaches) {
      for (const std::string& g : gains) spec.groups.emplace_back(a, g);
    }
  }
  const YAML::Node scenes = root["scenes"];
  if (!scenes || !scenes.IsSequence() || scenes.size() == 0) {
    fail(file, "scenes", "expected a non-empty list of {preset, seed[, size_scale]} or {file}");
  }
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string f = "scenes[" + std::to_string(i) + "]";
    const YAML::Node s = scenes[i];
    if (!s.IsMap()) fail(file, f, "expected {preset, seed[, size_scale]} or {file}");
    ExperimentScene e;
    for (const auto& kv : s) {
      const std::string key = kv.first.as<std::string>();
      if (key == "preset") {
        e.preset = kv.second.as<std::string>();
        if (!parseHousePreset(e.preset)) {
          fail(file, f + ".preset", "got '" + e.preset + "', allowed: apartment, house, office");
        }
      } else if (key == "seed") {
        e.seed = scalar<uint64_t>(kv.second, file, f + ".seed");
      } else if (key == "size_scale") {
        e.size_scale = scalar<double>(kv.second, file, f + ".size_scale");
      } else if (key == "file") {
        e.file = internal::resolveAgainst(dir, kv.second.as<std::string>());
      } else {
        fail(file, f + "." + key, "unknown key (allowed: preset, seed, size_scale, file)");
      }
    }
    if (e.file.empty() && e.preset.empty()) fail(file, f, "needs a preset or a file");
    spec.scenes.push_back(e);
  }
  const YAML::Node seeds = root["seeds"];
  if (!seeds || !seeds.IsSequence() || seeds.size() == 0) fail(file, "seeds", "expected a non-empty list");
  for (size_t i = 0; i < seeds.size(); ++i) {
    spec.seeds.push_back(scalar<uint64_t>(seeds[i], file, "seeds[" + std::to_string(i) + "]"));
  }
  if (root["variants"]) {
    const YAML::Node v = root["variants"];
    if (!v.IsSequence() || v.size() == 0) fail(file, "variants", "expected a non-empty list");
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string f = "variants[" + std::to_string(i) + "]";
      if (!v[i].IsMap() || !v[i]["name"]) fail(file, f, "expected {name, config}");
      ExperimentVariant x;
      x.name = v[i]["name"].as<std::string>();
      if (x.name.empty() || x.name.find_first_of("/ ") != std::string::npos) {
        fail(file, f + ".name", "a non-empty name without '/' or spaces");
      }
      if (v[i]["config"]) {
        if (!v[i]["config"].IsMap()) fail(file, f + ".config", "expected a mapping");
        YAML::Node c = YAML::Clone(v[i]["config"]);
        absolutize(c, dir);
        x.overrides_yaml = YAML::Dump(c);
      }
      for (const auto& kv : v[i]) {
        const std::string key = kv.first.as<std::string>();
        if (key != "name" && key != "config") fail(file, f + "." + key, "unknown key");
      }
      spec.variants.push_back(x);
    }
  } else {
    spec.variants.push_back(ExperimentVariant{});
  }
  if (root["duration_s"]) spec.duration_s = scalar<double>(root["duration_s"], file, "duration_s");
  if (root["timeout_s"]) spec.timeout_s = scalar<double>(root["timeout_s"], file, "timeout_s");
  if (!(spec.duration_s > 0)) fail(file, "duration_s", "must be > 0");
  if (!(spec.timeout_s > 0)) fail(file, "timeout_s", "must be > 0");
  expandExperiment(spec);  // every episode's config must validate now, not mid-sweep
  return spec;
}

std::vector<SweepEpisode> expandExperiment(const ExperimentSpec& spec) {
  std::vector<SweepEpisode> out;
  const bool with_variant = spec.variants.size() > 1;
  for (const auto& [approach, gain] : spec.groups) {
    for (const ExperimentVariant& variant : spec.variants) {
      for (const ExperimentScene& scene : spec.scenes) {
        for (uint64_t seed : spec.seeds) {
          YAML::Node n = YAML::Load(spec.base_yaml);
          if (!n.IsMap()) n = YAML::Node(YAML::NodeType::Map);
          if (!variant.overrides_yaml.empty()) merge(n, YAML::Load(variant.overrides_yaml));
          n["approach"] = approach;
          n["planner"]["gain"]["set"] = gain;
          n["seed"] = seed;
          n["episode"]["duration_s"] = spec.duration_s;
          if (scene.file.empty()) {
            n["scene"]["file"] = "";
            n["scene"]["preset"] = scene.preset;
            n["scene"]["seed"] = scene.seed;
            n["scene"]["size_scale"] = scene.size_scale;
          } else {
            n["scene"]["file"] = scene.file;
          }
          SweepEpisode e;
          e.approach = approach;
          e.gain_set = gain;
          e.variant = variant.name;
          e.scene = scene.name();
          e.seed = seed;
          e.id = episodeId(e, with_variant);
          e.config = parseConfig(YAML::Dump(n), spec.file.string() + " (episode " + e.id + ")");
          out.push_back(std::move(e));
        }
      }
    }
  }
  return out;
}

bool validEpisodeRecord(const std::filesystem::path& dir, const std::string& config_yaml) {
  try {
    if (readFile(dir / "config.yaml") != config_yaml) return false;
    const auto j = nlohmann::json::parse(readFile(dir / "summary.json"));
    return j.contains("outcome") && j["outcome"].is_string() && j.contains("coverage_over_time");
  } catch (const std::exception&) {
    return false;
  }
}

SweepSummary runSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir, int jobs,
                      const std::filesystem::path& foresight_exe,
                      const std::function<void(const std::string&)>& progress) {
  if (jobs < 1) throw std::invalid_argument("--jobs: must be at least 1");
  const std::vector<SweepEpisode> episodes = expandExperiment(spec);
  ensureDirectory(out_dir / "episodes");
  writeFileAtomic(out_dir / "experiment.yaml", readFile(spec.file));

  // Runs counted by earlier invocations on this folder.
  std::map<std::string, int> previous_runs;
  try {
    const auto j = nlohmann::json::parse(readFile(out_dir / "sweep.json"));
    for (const auto& e : j.at("episodes")) previous_runs[e.at("id")] = e.at("runs").get<int>();
  } catch (const std::exception&) {
  }

  SweepSummary summary;
  summary.total = int(episodes.size());
  std::vector<std::string> yaml(episodes.size());
  std::vector<size_t> pending;
  for (size_t i = 0; i < episodes.size(); ++i) {
    const SweepEpisode& e = episodes[i];
    yaml[i] = configToYaml(e.config);
    SweepEpisodeStatus st{e.id, "pending", "", 0.0, previous_runs[e.id]};
    const std::filesystem::path dir = out_dir / "episodes" / e.id;
    if (validEpisodeRecord(dir, yaml[i])) {
      st.status = "done";
      ++summary.done;
      ++summary.skipped;
    } else {
      pending.push_back(i);
    }
    summary.episodes.push_back(st);
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  struct Running {
    size_t index;
    pid_t pid;
    double started;
    bool timed_out = false;
  };
  std::vector<Running> running;
  int finished_now = 0;

  auto writeManifest = [&] {
    nlohmann::ordered_json j;
    j["experiment"] = spec.name;
    j["experiment_file"] = spec.file.string();
    j["jobs"] = jobs;
    j["total"] = summary.total;
    j["done"] = summary.done;
    j["failed"] = summary.failed;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (size_t i = 0; i < episodes.size(); ++i) {
      const SweepEpisode& e = episodes[i];
      const SweepEpisodeStatus& s = summary.episodes[i];
      list.push_back({{"id", e.id},          {"approach", e.approach}, {"gain_set", e.gain_set},
                      {"variant", e.variant}, {"scene", e.scene},       {"seed", e.seed},
                      {"status", s.status},  {"reason", s.reason},     {"wall_s", s.wall_s},
                      {"runs", s.runs},      {"folder", "episodes/" + e.id},
                      {"log", "episodes/" + e.id + "/log.txt"}});
    }
    j["episodes"] = list;
    writeFileAtomic(out_dir / "sweep.json", j.dump(2) + "\n");
  };
  auto report = [&] {
    if (!progress) return;
    const int total = summary.total;
    const int finished = summary.done + summary.failed;
    const int width = 30;
    const int filled = total ? width * finished / total : width;
    std::ostringstream line;
    line << "[" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), '-')
         << "] " << finished << "/" << total << " (" << summary.failed << " failed, "
         << running.size() << " running), " << duration(elapsed()) << " elapsed";
    const int left = total - finished;
    if (finished_now > 0 && left > 0) {
      line << ", ETA " << duration(elapsed() / finished_now * left);
    }
    progress(line.str());
  };
  writeManifest();
  if (summary.skipped > 0 && progress) {
    progress(std::to_string(summary.skipped) + " of " + std::to_string(summary.total) +
             " episodes already have valid records; " + std::to_string(pending.size()) +
             " to run");
  }
  report();

  size_t next = 0;
  const pid_t sweep_pid = getpid();
  while (next < pending.size() || !running.empty()) {
    bool spawned = false;
    while (next < pending.size() && int(running.size()) < jobs) {
      const size_t i = pending[next++];
      const std::filesystem::path dir = out_dir / "episodes" / episodes[i].id;
      std::filesystem::remove_all(dir);  // a broken or stale record is rerun from scratch
      ensureDirectory(dir);
      writeFileAtomic(dir / "episode.yaml", yaml[i]);
      const std::string log = (dir / "log.txt").string();
      const std::string cfg = (dir / "episode.yaml").string();
      const std::string out = dir.string();
      const std::string exe = foresight_exe.string();
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("sweep: fork failed");
      if (pid == 0) {
        // The episode dies with the sweep, so a killed sweep leaves no orphan writing records.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != sweep_pid) _exit(125);
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
          dup2(fd, 1);
          dup2(fd, 2);
          close(fd);
        }
        execl(exe.c_str(), exe.c_str(), "explore", "--config", cfg.c_str(), "--out", out.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
      }
      ++summary.episodes[i].runs;
      summary.episodes[i].status = "running";
      running.push_back({i, pid, elapsed()});
      spawned = true;
    }
    if (spawned) writeManifest();
    int status = 0;
    const pid_t done_pid = waitpid(-1, &status, WNOHANG);
    if (done_pid <= 0) {
      for (Running& r : running) {
        if (!r.timed_out && elapsed() - r.started > spec.timeout_s) {
          kill(r.pid, SIGKILL);
          r.timed_out = true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    auto it = std::find_if(running.begin(), running.end(),
                           [&](const Running& r) { return r.pid == done_pid; });
    if (it == running.end()) continue;
    const size_t i = it->index;
    SweepEpisodeStatus& st = summary.episodes[i];
    st.wall_s = elapsed() - it->started;
    const std::filesystem::path dir = out_dir / "episodes" / episodes[i].id;
    const bool ok_exit = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok_exit && validEpisodeRecord(dir, yaml[i])) {
      st.status = "done";
      st.reason.clear();
      ++summary.done;
    } else {
      st.status = "failed";
      if (it->timed_out) {
        st.reason = "timeout: killed after " + duration(spec.timeout_s);
      } else if (WIFSIGNALED(status)) {
        st.reason = "killed by signal " + std::to_string(WTERMSIG(status));
      } else if (!ok_exit) {
        st.reason = "exit status " + std::to_string(WEXITSTATUS(status));
      } else {
        st.reason = "exited 0 without a valid record";
      }
      const std::string last = lastLine(dir / "log.txt");
      if (!last.empty()) st.reason += ": " + last;
      ++summary.failed;
      if (progress) progress("episode " + episodes[i].id + " failed (" + st.reason + ")");
    }
    running.erase(it);
    ++finished_now;
    writeManifest();
    report();
  }
  return summary;
}

}  // namespace foresight
