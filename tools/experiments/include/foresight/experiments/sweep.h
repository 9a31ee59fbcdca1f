#pragma once
/// `foresight sweep` (thesis chapter 5 as a command): an experiment's episodes (experiment.h)
/// each run as their own `foresight explore` process, J at a time (process_pool.h), with a log
/// and a wall-clock limit. Resumable:
/// an episode whose folder holds a valid record for the same config is not run again; a missing
/// or broken one is. The sweep manifest (sweep.json) says what ran, how it ended and where.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "foresight/experiments/experiment.h"

namespace foresight {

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

/// True if `dir` holds a complete record whose config.yaml equals `config_yaml`: summary.json
/// (written last) parses and has an outcome, timing.json parses, and metrics.csv (with at least
/// one row), decisions.csv and collisions.csv are whole (every row as wide as the header). Maps,
/// snapshots and trajectory.csv are not required: committed study results do not keep them.
bool validEpisodeRecord(const std::filesystem::path& dir, const std::string& config_yaml);

/// Runs the sweep into `out_dir` (episodes/<id>/ with the record and log.txt, sweep.json,
/// experiment.yaml) with `jobs` worker processes of the executable `foresight_exe`. Episodes
/// with a valid record are skipped; the others are (re)run. `progress` gets a progress line
/// (done / failed / running, elapsed, ETA) after every change.
SweepSummary runSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir, int jobs,
                      const std::filesystem::path& foresight_exe,
                      const std::function<void(const std::string&)>& progress);

}  // namespace foresight
