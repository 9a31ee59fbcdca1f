#pragma once
// What the two sweep back ends (sweep.cc: local processes, sweep_slurm.cc: a Slurm job array)
// share: the episodes and their state read from the folder, the manifest, the progress line.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "foresight/experiments/sweep.h"

namespace foresight::sweep_detail {

struct SweepPlan {
  std::filesystem::path out_dir;
  std::vector<SweepEpisode> episodes;
  std::vector<std::string> yaml;  ///< each episode's config.yaml
  SweepSummary summary;           ///< done (valid record) or as the last manifest said
  /// Episodes without a valid record, pairs first: seed by seed, scene by scene.
  std::vector<size_t> pending;
  std::string previous_backend;   ///< of the manifest found, if any
};

/// Reads the experiment's episodes and the folder: a valid record is done; every other episode
/// keeps what the last manifest said of it (runs; status, reason and Slurm task for the slurm
/// back end). Creates out_dir/episodes and copies the experiment file in.
SweepPlan planSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir);

/// Removes a broken or stale record and writes the episode's config for a fresh run.
void prepareEpisodeFolder(const std::filesystem::path& dir, const std::string& yaml);

/// The log's last line (at most 300 characters), or "".
std::string lastLine(const std::filesystem::path& log);

/// sweep.json (atomically).
void writeManifest(const ExperimentSpec& spec, const SweepPlan& plan, const std::string& backend,
                   int jobs);

/// "[#####-----] 3/8 (1 failed, 2 running), 4m elapsed, ETA 9m" (`extra`: after "running").
std::string progressLine(const SweepSummary& s, size_t running, const std::string& extra,
                         double elapsed_s, int finished_now);

}  // namespace foresight::sweep_detail
