#pragma once
/// Experiment files (config/experiments/*.yaml, thesis chapter 5 as files): approaches × gain
/// sets (or explicit groups) × config variants × scenes × seeds, and their expansion into the
/// episodes a sweep runs. Read with the same strict YAML reader as every other file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "foresight/experiments/slurm.h"
#include "foresight/pipeline/config.h"

namespace foresight {

struct ExperimentScene {
  std::string preset;  ///< generator preset, or empty when `file` is set
  uint64_t seed = 1;
  double size_scale = 1.0;
  std::string file;    ///< a scene folder (absolute after loading)
  std::string name() const;
};

struct ExperimentVariant {
  std::string name = "default";
  std::string overrides_yaml;  ///< a partial config (YAML mapping), merged over the base
};

/// A paired comparison declared with the experiment, before it runs (DESIGN.md §7; the study
/// rule "declare comparison times before running"): every group against a named baseline
/// group, pair by pair (same variant, scene and seed), at the declared times.
struct ExperimentComparison {
  std::string baseline_approach, baseline_gain_set;
  std::vector<double> times_s;  ///< simulated times at which coverage is compared
  int resamples = 2000;         ///< bootstrap resamples of the pairs
  uint64_t seed = 1;            ///< of the bootstrap
  bool declared() const { return !baseline_approach.empty(); }
  std::string baselineGroup() const { return baseline_approach + "+" + baseline_gain_set; }
};

struct ExperimentSpec {
  std::string name;
  std::filesystem::path file;  ///< where it was read from (relative paths resolve against it)
  /// The base config: the merged YAML of `base_config` (a file) and `config` (a mapping).
  std::string base_yaml;
  /// (approach, gain set) pairs: the cross product of `approaches` × `gain_sets`, or the
  /// experiment's explicit `groups` list.
  std::vector<std::pair<std::string, std::string>> groups;
  std::vector<ExperimentScene> scenes;
  std::vector<uint64_t> seeds;
  std::vector<ExperimentVariant> variants;
  double duration_s = 900;
  /// Wall-clock limit of one episode; a hung episode is killed and recorded as failed.
  double timeout_s = 3600;
  /// false: the episodes' records leave out the final maps and the replay voxels (`explore
  /// --no-maps`; ~250 MB an episode on large_flat, 30 GB for a 120-episode study). Not part of
  /// any episode's config: changing it keeps every record valid.
  bool record_maps = true;
  ExperimentComparison comparison;
  /// Resources per episode for `sweep --backend slurm` (the `slurm:` section; the local back
  /// end ignores it).
  SlurmOptions slurm;
};

/// Reads an experiment file (config/experiments/*.yaml). Unknown keys, empty lists, unknown
/// approaches, gain sets or presets, and configs that do not validate throw
/// std::invalid_argument naming the file and the field.
ExperimentSpec loadExperiment(const std::filesystem::path& file);

struct SweepEpisode {
  std::string id;  ///< folder name under episodes/
  std::string approach, gain_set, scene, variant;
  uint64_t seed = 0;
  ForesightConfig config;
};

/// The cross product, in a fixed order (group, variant, scene, seed).
std::vector<SweepEpisode> expandExperiment(const ExperimentSpec& spec);

}  // namespace foresight
