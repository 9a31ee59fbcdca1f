#include "foresight/experiments/experiment.h"

#include <map>

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "foresight/io/record_text.h"
#include "foresight/io/yaml_reader.h"
#include "foresight/mapping/map_views.h"
#include "foresight/planning/gain.h"
#include "foresight/scenes/house_generator.h"

namespace foresight {
namespace {

using io::YamlReader;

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
    parent[key] = io::resolveAgainst(std::filesystem::absolute(dir), parent[key].as<std::string>());
  };
  if (!node.IsMap()) return;
  fix(node["ssc"], "weights");
  fix(node["scene"], "file");
}

// A partial config (a mapping, possibly absent) with its relative paths made absolute.
YAML::Node partialConfig(YamlReader& r, const std::string& key, const std::filesystem::path& dir) {
  const YAML::Node n = r.raw(key);
  if (!n || n.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!n.IsMap()) r.fail(key, "expected a mapping (a partial config)");
  YAML::Node c = YAML::Clone(n);
  absolutize(c, dir);
  return c;
}

// A config file named by an experiment (base_config), its relative paths made absolute.
YAML::Node partialConfigFile(const std::filesystem::path& file) {
  YAML::Node n = io::parseYaml(io::readConfigText(file), file.string());
  if (n.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!n.IsMap()) throw std::invalid_argument(file.string() + ": <top level>: expected a mapping");
  absolutize(n, file.parent_path());
  return n;
}

std::vector<std::string> names(YamlReader& r, const std::string& key) {
  std::vector<std::string> out(r.listSize(key, true));
  for (size_t i = 0; i < out.size(); ++i) r.readElement(key, i, &out[i]);
  return out;
}

std::string indexed(const YamlReader& r, const std::string& key, size_t i) {
  return r.file() + ": " + r.field(key) + "[" + std::to_string(i) + "]";
}

std::string episodeId(const SweepEpisode& e, bool with_variant) {
  std::string id = e.approach + "-" + e.gain_set + "-";
  if (with_variant) id += e.variant + "-";
  return id + e.scene + "-s" + std::to_string(e.seed);
}

}  // namespace

std::string ExperimentScene::name() const {
  if (!file.empty()) return std::filesystem::path(file).filename().string();
  std::ostringstream s;
  s << preset << "_" << seed;
  if (size_scale != 1.0) s << "_x" << io::fixed(size_scale, 2);
  return s.str();
}

ExperimentSpec loadExperiment(const std::filesystem::path& file) {
  YamlReader r(io::parseYaml(io::readConfigText(file), file.string()), file.string(), "");
  ExperimentSpec spec;
  spec.file = std::filesystem::absolute(file);
  const std::filesystem::path dir = spec.file.parent_path();
  spec.name = file.stem().string();
  r.read("name", &spec.name);

  YAML::Node base(YAML::NodeType::Map);
  std::string base_config;
  r.read("base_config", &base_config);
  if (!base_config.empty()) base = partialConfigFile(dir / base_config);
  merge(base, partialConfig(r, "config", dir));
  spec.base_yaml = YAML::Dump(base);

  const size_t num_groups = r.listSize("groups", false);
  const size_t num_approaches = r.listSize("approaches", false);
  const size_t num_gain_sets = r.listSize("gain_sets", false);
  if (r.has("groups")) {
    if (num_approaches > 0 || num_gain_sets > 0) {
      r.fail("groups", "give either groups or approaches and gain_sets, not both");
    }
    if (num_groups == 0) r.fail("groups", "expected a non-empty list of {approach, gain_set}");
    for (size_t i = 0; i < num_groups; ++i) {
      YamlReader g = r.element("groups", i);
      std::string approach, gain;
      g.read("approach", &approach);
      g.read("gain_set", &gain);
      g.finish();
      if (approach.empty() || gain.empty()) {
        throw std::invalid_argument(indexed(r, "groups", i) + ": expected {approach, gain_set}");
      }
      approachByName(approach, r.file() + ": " + g.field("approach"));
      parseGainSet(gain, r.file() + ": " + g.field("gain_set"));
      spec.groups.emplace_back(approach, gain);
    }
  } else {
    const auto approaches = names(r, "approaches");
    const auto gains = names(r, "gain_sets");
    for (size_t i = 0; i < approaches.size(); ++i) {
      approachByName(approaches[i], indexed(r, "approaches", i));
    }
    for (size_t i = 0; i < gains.size(); ++i) parseGainSet(gains[i], indexed(r, "gain_sets", i));
    for (const std::string& a : approaches) {
      for (const std::string& g : gains) spec.groups.emplace_back(a, g);
    }
  }

  const size_t num_scenes = r.listSize("scenes", true);
  for (size_t i = 0; i < num_scenes; ++i) {
    YamlReader s = r.element("scenes", i);
    ExperimentScene e;
    HousePreset preset = HousePreset::kHouse;
    const bool has_preset = s.has("preset");
    s.read("preset", &preset, kHousePresetNames);
    s.read("seed", &e.seed);
    s.read("size_scale", &e.size_scale);
    s.read("file", &e.file);
    s.finish();
    if (has_preset) e.preset = std::string(housePresetName(preset));
    if (!e.file.empty()) e.file = io::resolveAgainst(dir, e.file);
    if (e.file.empty() && e.preset.empty()) {
      throw std::invalid_argument(indexed(r, "scenes", i) + ": needs a preset or a file");
    }
    spec.scenes.push_back(e);
  }
  spec.seeds.resize(r.listSize("seeds", true));
  for (size_t i = 0; i < spec.seeds.size(); ++i) r.readElement("seeds", i, &spec.seeds[i]);

  const size_t num_variants = r.listSize("variants", false);
  for (size_t i = 0; i < num_variants; ++i) {
    YamlReader v = r.element("variants", i);
    ExperimentVariant x;
    x.name.clear();
    v.read("name", &x.name);
    // The name becomes part of folder names and plot labels: letters, digits, '_', '-', '.'.
    if (x.name.empty() || x.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                    "0123456789_-.") != std::string::npos ||
        x.name == "." || x.name == "..") {
      v.fail("name", "got '" + x.name + "', allowed: a non-empty name of letters, digits, '_', '-', '.'");
    }
    // A variant's overrides: its base_config file (a regime, config/regimes/), then its config.
    std::string variant_base;
    v.read("base_config", &variant_base);
    YAML::Node overrides(YAML::NodeType::Map);
    if (!variant_base.empty()) overrides = partialConfigFile(dir / variant_base);
    merge(overrides, partialConfig(v, "config", dir));
    if (overrides.size() > 0) x.overrides_yaml = YAML::Dump(overrides);
    v.finish();
    spec.variants.push_back(x);
  }
  if (spec.variants.empty()) spec.variants.push_back(ExperimentVariant{});
  r.read("duration_s", &spec.duration_s);
  r.read("timeout_s", &spec.timeout_s);
  r.read("record_maps", &spec.record_maps);
  if (r.has("comparison")) {
    YamlReader c = r.child("comparison");
    ExperimentComparison& k = spec.comparison;
    YamlReader b = c.child("baseline");
    b.read("approach", &k.baseline_approach);
    b.read("gain_set", &k.baseline_gain_set);
    b.finish();
    k.times_s.resize(c.listSize("times_s", true));
    for (size_t i = 0; i < k.times_s.size(); ++i) c.readElement("times_s", i, &k.times_s[i]);
    c.read("resamples", &k.resamples);
    c.read("seed", &k.seed);
    c.finish();
    const auto group = std::make_pair(k.baseline_approach, k.baseline_gain_set);
    if (std::find(spec.groups.begin(), spec.groups.end(), group) == spec.groups.end()) {
      c.fail("baseline", "must be one of the experiment's groups {approach, gain_set}; got {" +
                             k.baseline_approach + ", " + k.baseline_gain_set + "}");
    }
    for (double t : k.times_s) {
      if (!(t > 0 && t <= spec.duration_s)) {
        c.fail("times_s", "every time must lie in (0, duration_s = " + io::fixed(spec.duration_s, 0) +
                              "]; got " + io::fixed(t, 3));
      }
    }
    if (k.resamples < 100 || k.resamples > 1000000) c.fail("resamples", "must be in [100, 1000000]");
  }
  if (r.has("slurm")) {
    YamlReader c = r.child("slurm");
    SlurmOptions& o = spec.slurm;
    c.read("partition", &o.partition);
    c.read("account", &o.account);
    c.read("time_limit", &o.time_limit);
    c.read("mem", &o.mem);
    c.read("cpus_per_task", &o.cpus_per_task);
    c.read("max_running", &o.max_running);
    o.extra_args.resize(c.listSize("extra_args", false));
    for (size_t i = 0; i < o.extra_args.size(); ++i) c.readElement("extra_args", i, &o.extra_args[i]);
    c.finish();
    if (r.raw("slurm")["cpus_per_task"] && o.cpus_per_task < 1) c.fail("cpus_per_task", "must be >= 1");
    if (r.raw("slurm")["max_running"] && o.max_running < 1) c.fail("max_running", "must be >= 1");
    o.validate(r.file());
  }
  r.finish();
  if (!(spec.duration_s > 0)) r.fail("duration_s", "must be > 0");
  if (!(spec.timeout_s > 0)) r.fail("timeout_s", "must be > 0");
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
  // Each episode writes the folder named by its id: two with one id would share a record.
  std::map<std::string, size_t> first;
  for (size_t i = 0; i < out.size(); ++i) {
    if (!first.emplace(out[i].id, i).second) {
      throw std::invalid_argument(
          spec.file.string() + ": two episodes would share the record folder '" + out[i].id +
          "': seeds, groups and variant names must be distinct, and scenes must differ in preset, "
          "seed, size_scale (to two decimals) or file name");
    }
  }
  return out;
}

}  // namespace foresight
