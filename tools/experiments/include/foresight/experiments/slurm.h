#pragma once
/// Slurm, as the sweep's cluster back end sees it: the `slurm:` resources of an experiment file,
/// running Slurm's own commands (sbatch, scontrol, sacct) from argument vectors — never through a
/// shell —, and reading what they print. Nothing here keeps state: the sweep folder does
/// (sweep.h), so any machine that sees the folder and the cluster can resume or refresh a study.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace foresight {

/// Resources of one array task (one episode), from an experiment's `slurm:` section and the
/// command line (which wins). Empty or 0 fields are left to the cluster's defaults, except the
/// time limit, which defaults to the experiment's `timeout_s`.
struct SlurmOptions {
  std::string partition, account;
  std::string time_limit;  ///< in a form sbatch's --time takes: "90", "1:30:00", "2-00:00:00"
  std::string mem;         ///< sbatch --mem: "4G", "4096" (MB)
  int cpus_per_task = 0;
  int max_running = 0;     ///< array throttle (--array=...%N); 0: no limit
  std::vector<std::string> extra_args;  ///< further sbatch options, each starting with '-'

  /// The command line's fields over this one's.
  SlurmOptions overriddenBy(const SlurmOptions& cli) const;
  /// Throws std::invalid_argument naming `where` and the field for a value sbatch would refuse
  /// or misread (a time that is not a Slurm duration, memory that is not a size, an extra
  /// argument that is not an option).
  void validate(const std::string& where) const;
};

/// sbatch's --time for a limit in seconds: whole minutes, rounded up (Slurm's unit).
std::string slurmMinutes(double seconds);

/// What a command printed and how it ended.
struct CommandResult {
  int exit_status = -1;  ///< -1 when it could not be started or a signal ended it
  std::string out, err;
};

/// Runs `argv` (argv[0] looked up on PATH) with stdin from /dev/null and its stdout and stderr
/// captured; no shell is involved.
CommandResult runCommand(const std::vector<std::string>& argv);

/// One array task's state as Slurm reports it.
struct SlurmTaskState {
  std::string state;   ///< Slurm's job state: PENDING, RUNNING, COMPLETED, FAILED, TIMEOUT, ...
  std::string reason;  ///< Slurm's reason ("None", "TimeLimit", "NonZeroExitCode", ...)
  int exit_code = 0;   ///< the task's exit status (ExitCode's first field)
  int signal = 0;      ///< the signal that ended it (ExitCode's second field)
  double run_s = 0;    ///< RunTime / Elapsed
};

/// True for states in which a task may still run or write its record (pending, running,
/// completing, suspended, requeued, ...); false for the end states.
bool slurmStateIsLive(const std::string& state);

/// Keys of the maps below: "<array job id>_<task index>", as squeue prints an array task.
using SlurmTasks = std::map<std::string, SlurmTaskState>;

/// `scontrol -o show job <id>` (one job per line: tasks that started are their own line, the
/// pending rest one line with a range such as ArrayTaskId=3-9%2).
SlurmTasks parseScontrolJobs(const std::string& text);
/// `sacct --parsable2 --noheader --format=JobID,State,ExitCode,ElapsedRaw`; step lines
/// (123_4.batch) are skipped, "CANCELLED by 0" is CANCELLED.
SlurmTasks parseSacct(const std::string& text);
/// "00:01:21", "1-02:03:04", "5:07" as seconds; -1 when not a duration.
double parseSlurmDuration(const std::string& text);
/// sbatch --parsable's "123" or "123;cluster": the job id; throws std::runtime_error otherwise.
std::string parseSbatchJobId(const std::string& text);

/// The states of every task of the given array jobs that Slurm still knows: scontrol first (the
/// controller keeps finished jobs for MinJobAge), sacct for the rest where accounting is on. An
/// unknown job id is simply absent; a controller that cannot be reached throws
/// std::runtime_error with scontrol's message.
SlurmTasks querySlurm(const std::set<std::string>& array_job_ids);

}  // namespace foresight
