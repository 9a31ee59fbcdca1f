// The slurm back end of `foresight sweep` (sweep.h): one job array per submission, states from
// Slurm itself, the sweep folder as the only shared state.
#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "foresight/common/atomic_file.h"
#include "foresight/experiments/process_pool.h"
#include "foresight/experiments/sweep.h"
#include "sweep_internal.h"

namespace foresight {
namespace {

using namespace sweep_detail;

// The batch script every array task runs: its arguments, as given to sbatch, exec'd. No string
// of the experiment reaches a shell: paths and ids travel as arguments ("$@", quoted).
constexpr const char* kTaskScript =
    "#!/bin/sh\n"
    "# Written by foresight sweep --backend slurm: runs its arguments (foresight sweep-task ...).\n"
    "exec \"$@\"\n";

// Slurm job names: the experiment's name, reduced to characters every Slurm tool prints as is.
std::string jobName(const std::string& experiment) {
  std::string n = "foresight-";
  for (char c : experiment) n += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return n.substr(0, 64);
}

std::string arrayJobOf(const std::string& task) { return task.substr(0, task.find('_')); }

// "Slurm TIMEOUT (TimeLimit), exit 0 signal 15".
std::string describe(const SlurmTaskState& t) {
  std::string s = "Slurm " + t.state;
  if (!t.reason.empty() && t.reason != "None") s += " (" + t.reason + ")";
  if (t.exit_code != 0 || t.signal != 0) {
    s += ", exit status " + std::to_string(t.exit_code);
    if (t.signal != 0) s += " signal " + std::to_string(t.signal);
  }
  return s;
}

// Updates every episode that is not done from the folder and from Slurm; recounts.
void refresh(SweepPlan& plan) {
  SweepSummary& summary = plan.summary;
  std::set<std::string> arrays;
  for (const SweepEpisodeStatus& st : summary.episodes) {
    if (st.status != "done" && !st.slurm_job.empty()) arrays.insert(arrayJobOf(st.slurm_job));
  }
  const SlurmTasks tasks = arrays.empty() ? SlurmTasks{} : querySlurm(arrays);
  summary.done = summary.failed = summary.queued = summary.running = 0;
  for (size_t i = 0; i < plan.episodes.size(); ++i) {
    SweepEpisodeStatus& st = summary.episodes[i];
    const std::filesystem::path dir = plan.out_dir / "episodes" / st.id;
    const auto t = st.slurm_job.empty() ? tasks.end() : tasks.find(st.slurm_job);
    if (t != tasks.end()) {
      st.slurm_state = t->second.state;
      if (t->second.run_s > 0) st.wall_s = t->second.run_s;
    }
    const bool live = t != tasks.end() && slurmStateIsLive(t->second.state);
    if (st.status != "done" && !live && validEpisodeRecord(dir, plan.yaml[i], plan.rebases)) {
      st.status = "done";
      st.reason.clear();
    } else if (st.status == "done") {
      // counted below
    } else if (live) {
      st.status = t->second.state == "PENDING" ? "queued" : "running";
      st.reason = st.status == "queued" && t->second.reason != "None" ? t->second.reason : "";
    } else if (t != tasks.end()) {
      st.status = "failed";
      st.reason = t->second.state == "COMPLETED" ? "exited 0 without a valid record"
                                                 : describe(t->second);
      const std::string last = lastLine(dir / "log.txt");
      if (!last.empty()) st.reason += ": " + last;
    } else if (st.status == "queued" || st.status == "running") {
      // Slurm has forgotten the task (it ended longer than MinJobAge ago and accounting is off)
      // and it left no valid record.
      st.status = "failed";
      st.reason = "Slurm no longer knows task " + st.slurm_job + " and it left no valid record";
      const std::string last = lastLine(dir / "log.txt");
      if (!last.empty()) st.reason += ": " + last;
    }
    if (st.status == "done") ++summary.done;
    if (st.status == "failed") ++summary.failed;
    if (st.status == "queued") ++summary.queued;
    if (st.status == "running") ++summary.running;
  }
  // Left out by --only and not counted above (an earlier call's failure or live task is).
  summary.unselected = 0;
  for (size_t i : plan.unselected) {
    const std::string& status = summary.episodes[i].status;
    if (status != "done" && status != "failed" && status != "queued" && status != "running") {
      ++summary.unselected;
    }
  }
}

std::string liveArrays(const SweepSummary& s) {
  std::set<std::string> arrays;
  for (const SweepEpisodeStatus& st : s.episodes) {
    if (st.status == "queued" || st.status == "running") arrays.insert(arrayJobOf(st.slurm_job));
  }
  std::string out;
  for (const std::string& a : arrays) out += (out.empty() ? "" : ",") + a;
  return out;
}

// Submits `pending` as one array; returns the array job id.
std::string submit(const ExperimentSpec& spec, SweepPlan& plan, const std::vector<size_t>& pending,
                   const std::filesystem::path& exe, const SlurmOptions& options) {
  const std::filesystem::path slurm_dir = plan.out_dir / "slurm";
  ensureDirectory(slurm_dir);
  const std::filesystem::path script = slurm_dir / "task.sh";
  writeFileAtomic(script, kTaskScript);
  std::filesystem::permissions(script, std::filesystem::perms::owner_all |
                                           std::filesystem::perms::group_read |
                                           std::filesystem::perms::group_exec |
                                           std::filesystem::perms::others_read |
                                           std::filesystem::perms::others_exec);
  int n = 1;
  while (std::filesystem::exists(slurm_dir / ("submission-" + std::to_string(n) + ".txt"))) ++n;
  const std::filesystem::path list = slurm_dir / ("submission-" + std::to_string(n) + ".txt");
  std::string ids;
  for (size_t i : pending) ids += plan.episodes[i].id + "\n";
  writeFileAtomic(list, ids);
  for (size_t i : pending) {
    prepareEpisodeFolder(plan.out_dir / "episodes" / plan.episodes[i].id, plan.yaml[i]);
  }

  std::string array = "--array=0-" + std::to_string(pending.size() - 1);
  if (options.max_running > 0) array += "%" + std::to_string(options.max_running);
  std::vector<std::string> argv = {
      "sbatch", "--parsable", array, "--job-name=" + jobName(spec.name),
      "--output=" + (slurm_dir / "%A_%a.out").string(),
      "--time=" + (options.time_limit.empty() ? slurmMinutes(spec.timeout_s) : options.time_limit)};
  if (!options.partition.empty()) argv.push_back("--partition=" + options.partition);
  if (!options.account.empty()) argv.push_back("--account=" + options.account);
  if (options.cpus_per_task > 0) argv.push_back("--cpus-per-task=" + std::to_string(options.cpus_per_task));
  if (!options.mem.empty()) argv.push_back("--mem=" + options.mem);
  argv.insert(argv.end(), options.extra_args.begin(), options.extra_args.end());
  argv.insert(argv.end(), {script.string(), exe.string(), "sweep-task", "--out",
                           plan.out_dir.string(), "--tasks", list.string()});
  if (!spec.record_maps) argv.push_back("--no-maps");
  const CommandResult r = runCommand(argv);
  if (r.exit_status != 0) {
    std::string err = r.err;
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    for (size_t i : pending) {
      plan.summary.episodes[i].status = "pending";
      plan.summary.episodes[i].reason = "sbatch failed: " + err;
    }
    throw std::runtime_error("sbatch refused the array (exit status " +
                             std::to_string(r.exit_status) + "): " + err);
  }
  const std::string job = parseSbatchJobId(r.out);
  for (size_t k = 0; k < pending.size(); ++k) {
    SweepEpisodeStatus& st = plan.summary.episodes[pending[k]];
    st.status = "queued";
    st.reason.clear();
    st.slurm_job = job + "_" + std::to_string(k);
    st.slurm_state = "PENDING";
    st.wall_s = 0;
    ++st.runs;
  }
  return job;
}

}  // namespace

SweepSummary runSlurmSweep(const ExperimentSpec& spec, const std::filesystem::path& out_dir_arg,
                           const std::filesystem::path& foresight_exe,
                           const SlurmSweepRequest& request,
                           const std::function<void(const std::string&)>& progress) {
  const SlurmOptions options = spec.slurm.overriddenBy(request.options);
  options.validate("command line / " + spec.file.string());
  // Array tasks run elsewhere, in another working directory: absolute paths only.
  const std::filesystem::path out_dir = std::filesystem::absolute(out_dir_arg);
  SweepPlan plan = planSweep(spec, out_dir, /*dry=*/false, request.only);
  if (progress && !request.status_only) {
    for (const std::string& note : planNotes(plan)) progress(note);
  }
  if (plan.previous_backend == "local") {
    for (const SweepEpisodeStatus& st : plan.summary.episodes) {
      if (st.status == "running") {
        throw std::runtime_error((out_dir / "sweep.json").string() + ": episode " + st.id +
                                 " is running under the local back end; let that sweep finish "
                                 "(or stop it) before submitting to Slurm");
      }
    }
  }
  SweepSummary& summary = plan.summary;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const int done_before = summary.done;
  // A line when the counts change, or a minute after the last one (a log stays short).
  std::tuple<int, int, int, int> last_counts{-1, -1, -1, -1};
  double last_report_s = -1e9;
  auto report = [&] {
    if (!progress) return;
    const std::tuple<int, int, int, int> counts{summary.done, summary.failed, summary.running,
                                                summary.queued};
    if (counts == last_counts && elapsed() - last_report_s < 60) return;
    last_counts = counts;
    last_report_s = elapsed();
    const int finished_now = summary.done + summary.failed - done_before;
    progress(progressLine(summary, size_t(summary.running),
                          ", " + std::to_string(summary.queued) + " queued", elapsed(),
                          finished_now > 0 ? finished_now : 0));
  };
  refresh(plan);
  writeManifest(spec, plan, "slurm", 0);

  const std::string live = liveArrays(summary);
  if (!request.status_only && live.empty()) {
    std::vector<size_t> to_submit;
    for (size_t i : plan.pending) {
      if (summary.episodes[i].status != "done") to_submit.push_back(i);
    }
    if (to_submit.empty()) {
      if (progress) {
        progress(summary.unselected > 0
                     ? "every selected episode has a valid record (" +
                           std::to_string(summary.unselected) +
                           " more not selected by --only); nothing to submit"
                     : "all " + std::to_string(summary.total) +
                           " episodes have valid records; nothing to submit");
      }
    } else {
      if (progress && summary.done > 0) {
        progress(std::to_string(summary.done) + " of " + std::to_string(summary.total) +
                 " episodes already have valid records; " + std::to_string(to_submit.size()) +
                 " to submit" +
                 (summary.unselected > 0 ? ", " + std::to_string(summary.unselected) +
                                               " more not selected (--only)"
                                         : std::string()));
      }
      try {
        summary.submitted_job = submit(spec, plan, to_submit, foresight_exe, options);
      } catch (...) {
        writeManifest(spec, plan, "slurm", 0);
        throw;
      }
      refresh(plan);
      writeManifest(spec, plan, "slurm", 0);
      if (progress) {
        progress("submitted array job " + summary.submitted_job + " (" +
                 std::to_string(to_submit.size()) + " tasks)");
      }
    }
  } else if (!request.status_only) {
    if (!request.wait) {
      throw std::runtime_error(
          out_dir.string() + ": array job " + live + " still has " +
          std::to_string(summary.queued + summary.running) +
          " episodes queued or running; nothing submitted. Follow it with --wait, refresh "
          "sweep.json with --status, or cancel it (scancel " + live + ") and rerun");
    }
    if (progress) progress("array job " + live + " is still running; following it (nothing submitted)");
  }
  report();
  if (request.wait) {
    while (summary.queued + summary.running > 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(request.poll_s));
      const int failed_before = summary.failed;
      const SweepSummary before = summary;
      refresh(plan);
      writeManifest(spec, plan, "slurm", 0);
      if (progress && summary.failed > failed_before) {
        for (size_t i = 0; i < summary.episodes.size(); ++i) {
          if (summary.episodes[i].status == "failed" && before.episodes[i].status != "failed") {
            progress("episode " + summary.episodes[i].id + " failed (" + summary.episodes[i].reason + ")");
          }
        }
      }
      report();
    }
  }
  return summary;
}

void execSweepTask(const std::filesystem::path& out_dir, const std::filesystem::path& task_list,
                   const std::filesystem::path& foresight_exe, bool record_maps) {
  const char* index_text = std::getenv("SLURM_ARRAY_TASK_ID");
  if (index_text == nullptr || *index_text == '\0' ||
      std::string(index_text).find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument(
        "sweep-task: SLURM_ARRAY_TASK_ID is not set to a task index (this command runs inside "
        "an array task submitted by `foresight sweep --backend slurm`)");
  }
  const size_t index = std::stoul(index_text);
  std::istringstream in(readInputFile(task_list));
  std::vector<std::string> ids;
  for (std::string line; std::getline(in, line);) ids.push_back(line);
  if (index >= ids.size()) {
    throw std::invalid_argument(task_list.string() + ": no episode at task index " +
                                std::to_string(index) + " (the list has " +
                                std::to_string(ids.size()) + ")");
  }
  const std::string& id = ids[index];
  if (id.empty() || id == "." || id == ".." || id.find('/') != std::string::npos) {
    throw std::invalid_argument(task_list.string() + ": line " + std::to_string(index + 1) +
                                ": '" + id + "' is not an episode folder name");
  }
  const std::filesystem::path dir = out_dir / "episodes" / id;
  if (!std::filesystem::is_regular_file(dir / "episode.yaml")) {
    throw std::invalid_argument((dir / "episode.yaml").string() + ": missing (was the sweep folder moved or "
                                "resubmitted while this task waited?)");
  }
  const std::string log = (dir / "log.txt").string();
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(log + ": cannot be written (" + std::strerror(errno) + ")");
  std::vector<std::string> argv = episodeCommand(foresight_exe, dir, record_maps);
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::fflush(nullptr);
  dup2(fd, 1);
  dup2(fd, 2);
  close(fd);
  execv(args[0], args.data());
  const int err = errno;
  throw std::runtime_error(foresight_exe.string() + ": cannot be started (" + std::strerror(err) + ")");
}

}  // namespace foresight
