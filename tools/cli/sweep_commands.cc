// foresight sweep: an experiment's episodes in worker processes, resumable; and
// foresight report: its tables, plots and snapshots.
#include <unistd.h>

#include <cstdio>

#include "commands.h"
#include "foresight/experiments/report.h"
#include "foresight/experiments/sweep.h"

namespace foresight::cli {

void registerSweepCommands(CLI::App& app, Action* run) {
  {
    auto* cmd = app.add_subcommand(
        "sweep", "run an experiment's episodes (approaches x gains x scenes x seeds) in parallel, "
                 "on this machine or as a Slurm job array");
    auto experiment = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto jobs = std::make_shared<int>(1);
    auto backend = std::make_shared<std::string>("local");
    auto wait = std::make_shared<bool>(false);
    auto status = std::make_shared<bool>(false);
    auto poll = std::make_shared<double>(5.0);
    auto dry_run = std::make_shared<bool>(false);
    auto only = std::make_shared<std::vector<std::string>>();
    auto slurm = std::make_shared<SlurmOptions>();
    cmd->add_option("experiment", *experiment, "experiment file (config/experiments/*.yaml)")
        ->required();
    cmd->add_option("--out", *out, "sweep folder; rerunning on it resumes")->required();
    cmd->add_option("--backend", *backend,
                    "local: worker processes here; slurm: one job array (sbatch), states from "
                    "Slurm, sweep.json refreshed by --status or --wait")
        ->check(CLI::IsMember({"local", "slurm"}));
    auto* jobs_opt = cmd->add_option("--jobs,-j", *jobs,
                                     "local: episodes run at the same time (worker processes)")
                         ->check(CLI::Range(1, 256));
    cmd->add_flag("--dry-run", *dry_run,
                  "say which episodes have valid records and which would run (and in what order), "
                  "from the folder alone; run, submit and write nothing");
    cmd->add_option("--only", *only,
                    "run only these episodes, FIELD=VALUE with FIELD variant, group "
                    "(APPROACH+GAIN_SET), scene or seed; repeat it: values of one field are "
                    "alternatives, fields combine (--only variant=a --only seed=1); the others "
                    "keep their records and state for a later run")
        ->allow_extra_args(false);
    auto* g = cmd->add_option_group("slurm", "with --backend slurm (over the experiment's slurm: section)");
    auto* wait_opt = g->add_flag("--wait", *wait, "follow the array until every task has ended");
    auto* status_opt = g->add_flag("--status", *status, "refresh sweep.json from Slurm; submit nothing");
    auto* poll_opt = g->add_option("--poll", *poll, "seconds between refreshes with --wait")
                         ->check(CLI::Range(0.1, 3600.0));
    std::vector<CLI::Option*> slurm_only = {wait_opt, status_opt, poll_opt};
    slurm_only.push_back(g->add_option("--partition", slurm->partition, "sbatch --partition"));
    slurm_only.push_back(g->add_option("--account", slurm->account, "sbatch --account"));
    slurm_only.push_back(g->add_option("--time", slurm->time_limit,
                                       "time limit per episode (sbatch --time; default: the "
                                       "experiment's timeout_s)"));
    slurm_only.push_back(g->add_option("--cpus-per-task", slurm->cpus_per_task, "sbatch --cpus-per-task")
                             ->check(CLI::Range(1, 1024)));
    slurm_only.push_back(g->add_option("--mem", slurm->mem, "memory per episode (sbatch --mem)"));
    slurm_only.push_back(g->add_option("--max-running", slurm->max_running,
                                       "at most this many tasks at once (--array=...%N)")
                             ->check(CLI::Range(1, 100000)));
    slurm_only.push_back(g->add_option("--sbatch-arg", slurm->extra_args,
                                       "a further sbatch option, one per flag (--sbatch-arg=--qos=short)")
                             ->allow_extra_args(false));
    cmd->callback([=] {
      for (CLI::Option* o : slurm_only) {
        if (*backend != "slurm" && o->count() > 0) {
          throw CLI::ValidationError(o->get_name(), "only with --backend slurm");
        }
      }
      if (*backend == "slurm" && jobs_opt->count() > 0) {
        throw CLI::ValidationError("--jobs", "only with --backend local (Slurm decides how many "
                                             "tasks run at once; see --max-running)");
      }
      *run = [=] {
        const ExperimentSpec spec = loadExperiment(*experiment);
        const EpisodeSelection selection = parseEpisodeSelection(spec, *only);
        if (*dry_run) {
          const SweepPreview p = previewSweep(spec, *out, selection);
          for (const std::filesystem::path& from : p.other_checkouts) {
            std::printf("records written from another checkout (%s) are read with their file "
                        "paths as under %s\n",
                        from.string().c_str(), spec.file.parent_path().string().c_str());
          }
          const std::string unselected =
              p.unselected.empty() ? ""
                                   : " (" + std::to_string(p.unselected.size()) +
                                         " more without a valid record not selected by --only)";
          std::printf("%d of %d episodes have valid records; %zu would run%s%s\n", p.summary.skipped,
                      p.summary.total, p.to_run.size(), unselected.c_str(),
                      p.to_run.empty() ? "" : ", in this order:");
          for (const std::string& id : p.to_run) std::printf("  %s\n", id.c_str());
          if (!p.superseded.empty()) {
            std::printf("%zu of them hold complete records for another config, which would be "
                        "moved to %s/superseded/<id>:\n",
                        p.superseded.size(), out->c_str());
            for (const std::string& id : p.superseded) std::printf("  %s\n", id.c_str());
          }
          return;
        }
        const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
        const bool tty = isatty(fileno(stdout));
        auto print = [tty](const std::string& line) {
          if (tty && line.front() == '[') {
            std::printf("\r%s\033[K", line.c_str());
          } else {
            std::printf("%s%s\n", tty ? "\r" : "", line.c_str());
          }
          std::fflush(stdout);
        };
        if (*backend == "slurm") {
          SlurmSweepRequest request;
          request.options = *slurm;
          request.wait = *wait;
          request.status_only = *status;
          request.poll_s = *poll;
          request.only = selection;
          const SweepSummary s = runSlurmSweep(spec, *out, self, request, print);
          std::printf("%s%d episodes: %d done, %d failed, %d running, %d queued; manifest %s/sweep.json\n",
                      tty ? "\n" : "", s.total, s.done, s.failed, s.running, s.queued, out->c_str());
          for (const SweepEpisodeStatus& e : s.episodes) {
            if (e.status == "failed") std::printf("  failed %s: %s\n", e.id.c_str(), e.reason.c_str());
          }
          if (!*wait && s.running + s.queued > 0) {
            std::printf("follow with: foresight sweep %s --backend slurm --out %s --wait\n",
                        experiment->c_str(), out->c_str());
          }
          if (*wait && s.failed > 0) {
            throw std::runtime_error(std::to_string(s.failed) +
                                     " episodes failed (see sweep.json and their log.txt); rerun "
                                     "to resubmit them");
          }
          return;
        }
        const SweepSummary s = runSweep(spec, *out, *jobs, self, print, selection);
        std::printf("%s%d episodes: %d done (%d already), %d failed%s; manifest %s/sweep.json\n",
                    tty ? "\n" : "", s.total, s.done, s.skipped, s.failed,
                    s.unselected > 0 ? (", " + std::to_string(s.unselected) + " not selected").c_str() : "",
                    out->c_str());
        if (s.failed > 0) {
          throw std::runtime_error(std::to_string(s.failed) +
                                   " episodes failed (see their log.txt); rerun to retry them");
        }
      };
    });
  }
  {
    // Inside a Slurm array task (the batch script written by sweep --backend slurm).
    auto* cmd = app.add_subcommand("sweep-task", "(internal) run one array task of a Slurm sweep");
    cmd->group("");  // not listed in --help
    auto out = std::make_shared<std::string>();
    auto tasks = std::make_shared<std::string>();
    cmd->add_option("--out", *out, "sweep folder")->required();
    cmd->add_option("--tasks", *tasks, "the submission's task list")->required();
    auto no_maps = std::make_shared<bool>(false);
    cmd->add_flag("--no-maps", *no_maps, "the experiment's record_maps: false");
    cmd->callback([=] {
      *run = [=] {
        execSweepTask(*out, *tasks, std::filesystem::read_symlink("/proc/self/exe"), !*no_maps);
      };
    });
  }
  {
    auto* cmd = app.add_subcommand("report", "tables, plots and snapshots of a sweep folder");
    auto dir = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto baseline_from = std::make_shared<std::string>();
    auto baseline = std::make_shared<std::string>();
    cmd->add_option("sweep", *dir, "sweep folder (from foresight sweep)")->required();
    cmd->add_option("--out", *out, "report folder (default: SWEEP/report)");
    cmd->add_option("--baseline-from", *baseline_from,
                    "pair this sweep's runs with the baseline group's runs in another sweep "
                    "folder, by scene and seed (a baseline an earlier study flew)");
    cmd->add_option("--baseline", *baseline,
                    "APPROACH:GAIN_SET, the baseline group instead of the declared one");
    cmd->callback([=] {
      *run = [=] {
        const std::filesystem::path o = out->empty() ? std::filesystem::path(*dir) / "report" : std::filesystem::path(*out);
        ReportOptions options;
        options.baseline_from = *baseline_from;
        if (!baseline->empty()) {
          const size_t colon = baseline->find(':');
          if (colon == std::string::npos || colon == 0 || colon + 1 == baseline->size() ||
              baseline->find(':', colon + 1) != std::string::npos) {
            throw std::invalid_argument("--baseline: expected APPROACH:GAIN_SET (for example "
                                        "conventional:conventional), got '" + *baseline + "'");
          }
          options.baseline_approach = baseline->substr(0, colon);
          options.baseline_gain_set = baseline->substr(colon + 1);
        }
        const std::string md = writeReport(*dir, o, options);
        std::printf("%s\nwrote %s/{report.md,groups.csv,coverage_over_time.csv,*.png,snapshots/}\n",
                    md.c_str(), o.string().c_str());
      };
    });
  }
}

}  // namespace foresight::cli
