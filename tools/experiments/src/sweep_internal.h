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
  /// Where the folder's records may come from other checkouts (see RecordPathRebase): the
  /// experiment directories of earlier runs on it, this one's excluded.
  std::vector<RecordPathRebase> rebases;
  /// The experiment files of earlier runs on the folder other than this one (kept in sweep.json).
  std::vector<std::string> earlier_experiment_files;
  /// Pending episodes whose folder holds a complete record for another config.
  std::vector<size_t> superseded;
  /// Episodes without a valid record that the selection leaves out (not in `pending`).
  std::vector<size_t> unselected;
  std::vector<std::string> only_terms;  ///< the selection, as given (kept in sweep.json)
};

/// Reads the experiment's episodes and the folder: a valid record is done; every other episode
/// keeps what the last manifest said of it (runs; status, reason and Slurm task for the slurm
/// back end). Only episodes that `only` selects are pending; the others without a valid record
/// are `unselected`. Unless `dry`, creates out_dir/episodes and copies the experiment file in.
SweepPlan planSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir,
                    bool dry = false, const EpisodeSelection& only = {});

/// Writes the episode's config for a fresh run into an emptied folder: a broken record is
/// removed; a complete one (written for another config) is moved to
/// <out_dir>/superseded/<id>[.N] first, and that path is returned (else empty).
std::filesystem::path prepareEpisodeFolder(const std::filesystem::path& dir, const std::string& yaml);

/// The lines a sweep prints before it starts: records read from another checkout, complete
/// records that will be superseded.
std::vector<std::string> planNotes(const SweepPlan& plan);

/// The log's last line (at most 300 characters), or "".
std::string lastLine(const std::filesystem::path& log);

/// sweep.json (atomically).
void writeManifest(const ExperimentSpec& spec, const SweepPlan& plan, const std::string& backend,
                   int jobs);

/// "[#####-----] 3/8 (1 failed, 2 running), 4m elapsed, ETA 9m" (`extra`: after "running"; with
/// episodes not selected, ", N not selected" after it, and the ETA counts the selected only).
std::string progressLine(const SweepSummary& s, size_t running, const std::string& extra,
                         double elapsed_s, int finished_now);

}  // namespace foresight::sweep_detail
