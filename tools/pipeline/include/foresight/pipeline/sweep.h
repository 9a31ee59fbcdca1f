#pragma once
/// `foresight sweep` (thesis chapter 5 as a command): an experiment file expands into the cross
/// product approaches × gain sets × scenes × seeds × config variants; each episode runs as its
/// own `foresight explore` process, J at a time, with a log and a wall-clock limit. Resumable:
/// an episode whose folder holds a valid record for the same config is not run again; a missing
/// or broken one is. The sweep manifest (sweep.json) says what ran, how it ended and where.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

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

struct SweepEpisodeStatus {
  std::string id;
  std::string status;  ///< "done", "failed", "pending"
  std::string reason;  ///< why it failed (exit status, signal, timeout, invalid record)
  double wall_s = 0;
  int runs = 0;        ///< times this sweep folder started it
};

struct SweepSummary {
  int total = 0, done = 0, failed = 0, skipped = 0;
  std::vector<SweepEpisodeStatus> episodes;
};

/// True if `dir` holds a complete record (summary.json last written, parseable, with an
/// outcome) whose config.yaml equals `config_yaml`.
bool validEpisodeRecord(const std::filesystem::path& dir, const std::string& config_yaml);

/// Runs the sweep into `out_dir` (episodes/<id>/ with the record and log.txt, sweep.json,
/// experiment.yaml) with `jobs` worker processes of the executable `foresight_exe`. Episodes
/// with a valid record are skipped; the others are (re)run. `progress` gets a progress line
/// (done / failed / running, elapsed, ETA) after every change.
SweepSummary runSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir, int jobs,
                      const std::filesystem::path& foresight_exe,
                      const std::function<void(const std::string&)>& progress);

}  // namespace foresight
