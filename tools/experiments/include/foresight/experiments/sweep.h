#pragma once
/// `foresight sweep` (thesis chapter 5 as a command): an experiment's episodes (experiment.h)
/// each run as their own `foresight explore` process with a log and a wall-clock limit — J at a
/// time on this machine (the local back end, process_pool.h), or as one Slurm job array (the
/// slurm back end, slurm.h), the sweep folder being the only state they share. Resumable either
/// way: an episode whose folder holds a valid record for the same config is not run again; a
/// missing or broken one is. The sweep manifest (sweep.json) says what ran, how it ended and where.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "foresight/experiments/experiment.h"
#include "foresight/experiments/slurm.h"

namespace foresight {

struct SweepEpisodeStatus {
  std::string id;
  /// "done", "failed", "pending" (not started), "running"; on Slurm also "queued".
  std::string status;
  std::string reason;  ///< why it failed (exit status, signal, timeout, Slurm state, invalid record)
  double wall_s = 0;
  int runs = 0;        ///< times this sweep folder started (or submitted) it
  std::string slurm_job;    ///< its array task, "<array job id>_<index>" (slurm back end)
  std::string slurm_state;  ///< Slurm's last reported state of it
};

struct SweepSummary {
  int total = 0, done = 0, failed = 0, skipped = 0;
  int queued = 0, running = 0;  ///< slurm back end: tasks Slurm still holds
  /// Episodes without a valid record that this call leaves alone: not selected by `--only`.
  int unselected = 0;
  std::string submitted_job;    ///< slurm back end: the array job this call submitted, if any
  std::vector<SweepEpisodeStatus> episodes;
};

/// Which of an experiment's episodes a sweep call runs (`sweep --only FIELD=VALUE`, repeated):
/// an episode is selected when, for every field named, its value is one of those given for it
/// (values of one field: any of them; several fields: all of them). Episodes left out keep their
/// records and state and are run by a later call without the selection. Empty: every episode.
struct EpisodeSelection {
  std::vector<std::string> terms;                          ///< as given, for the manifest
  std::map<std::string, std::vector<std::string>> values;  ///< field -> accepted values
  bool empty() const { return values.empty(); }
  bool selects(const SweepEpisode& e) const;
};

/// Parses FIELD=VALUE terms. Fields: `variant` (its name; `default` without variants), `group`
/// (APPROACH+GAIN_SET, as the report names groups), `scene` (PRESET_SEED, or the scene folder's
/// name, as in episode ids) and `seed`. A field or value the experiment does not have is a
/// std::invalid_argument naming the term and what is allowed.
EpisodeSelection parseEpisodeSelection(const ExperimentSpec& spec,
                                       const std::vector<std::string>& terms);

/// A sweep folder written from another checkout (a study's results committed or copied, then
/// resumed from a clone elsewhere): its records name files (weights, scene meshes) by absolute
/// paths under `from`, the directory of the experiment file that wrote them (sweep.json's
/// `experiment_file`, and `earlier_experiment_files` of the runs before); read as the same paths
/// relative to `to`, this run's experiment directory.
struct RecordPathRebase {
  std::filesystem::path from, to;
};

/// True if `dir` holds a complete record whose config.yaml equals `config_yaml`: summary.json
/// (written last) parses and has an outcome, timing.json parses, and metrics.csv (with at least
/// one row), decisions.csv and collisions.csv are whole (every row as wide as the header). Maps,
/// snapshots and trajectory.csv are not required: committed study results do not keep them.
/// A recorded config whose file paths differ is also compared with them rebased by each of
/// `rebases` in turn.
bool validEpisodeRecord(const std::filesystem::path& dir, const std::string& config_yaml,
                        const std::vector<RecordPathRebase>& rebases = {});

/// What a sweep would do on `out_dir`, read without writing anything (`sweep --dry-run`).
struct SweepPreview {
  SweepSummary summary;              ///< done: episodes with a valid record
  std::vector<std::string> to_run;   ///< in the order they would start (pairs first)
  /// Episodes whose folder holds a complete record for another config: moved to
  /// `superseded/<id>` before they are run again, never deleted.
  std::vector<std::string> superseded;
  /// Episodes without a valid record that the selection leaves out.
  std::vector<std::string> unselected;
  /// The other checkouts' experiment directories the folder's records may come from.
  std::vector<std::filesystem::path> other_checkouts;
};
SweepPreview previewSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir,
                          const EpisodeSelection& only = {});

/// Runs the sweep into `out_dir` (episodes/<id>/ with the record and log.txt, sweep.json,
/// experiment.yaml) with `jobs` worker processes of the executable `foresight_exe`. Episodes
/// with a valid record are skipped; the others are (re)run. `progress` gets a progress line
/// (done / failed / running, elapsed, ETA) after every change.
/// With a selection (`only`), only the selected episodes run. The local back end refuses a
/// folder whose manifest has episodes queued or running on Slurm.
SweepSummary runSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir, int jobs,
                      const std::filesystem::path& foresight_exe,
                      const std::function<void(const std::string&)>& progress,
                      const EpisodeSelection& only = {});

/// What `foresight sweep --backend slurm` is asked to do.
struct SlurmSweepRequest {
  SlurmOptions options;   ///< the command line's resources, over the experiment's `slurm:`
  bool wait = false;      ///< follow the array until every task has ended
  bool status_only = false;  ///< refresh sweep.json from Slurm; submit nothing
  double poll_s = 5;      ///< seconds between refreshes while following
  EpisodeSelection only;  ///< submit only these episodes (`--only`)
};

/// The slurm back end. Refreshes every episode's state from Slurm (scontrol, sacct) and the
/// folder (a valid record is done, whatever Slurm says). Then, unless `status_only`: if tasks of
/// an earlier submission are still queued or running, nothing is submitted — with `wait` they
/// are followed, without it std::runtime_error says so —; otherwise the missing and failed
/// episodes are submitted as one job array (`sbatch`, one task per episode running
/// `foresight sweep-task`, which runs `foresight explore` into the episode's folder). A task
/// that failed, was cancelled, ran out of time or lost its node is recorded failed with Slurm's
/// state and reason and its log's last line. `foresight_exe` and `out_dir` must be reachable
/// at the same paths on the cluster's nodes (a shared filesystem).
SweepSummary runSlurmSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir,
                           const std::filesystem::path& foresight_exe,
                           const SlurmSweepRequest& request,
                           const std::function<void(const std::string&)>& progress);

/// The command one episode of a sweep runs, on either back end: `foresight explore` on the
/// folder's episode.yaml into the folder, with --no-maps unless `record_maps`.
std::vector<std::string> episodeCommand(const std::filesystem::path& foresight_exe,
                                        const std::filesystem::path& episode_dir, bool record_maps);

/// `foresight sweep-task` (inside a Slurm array task): the episode at index SLURM_ARRAY_TASK_ID
/// of `task_list` (one episode id per line, written at submission) — its stdout and stderr to
/// episodes/<id>/log.txt, then exec'd as episodeCommand. Returns only by throwing.
[[noreturn]] void execSweepTask(const std::filesystem::path& out_dir,
                                const std::filesystem::path& task_list,
                                const std::filesystem::path& foresight_exe, bool record_maps);

}  // namespace foresight
