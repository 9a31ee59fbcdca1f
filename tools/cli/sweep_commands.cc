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
        "sweep", "run an experiment's episodes (approaches x gains x scenes x seeds) in parallel");
    auto experiment = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto jobs = std::make_shared<int>(1);
    cmd->add_option("experiment", *experiment, "experiment file (config/experiments/*.yaml)")
        ->required();
    cmd->add_option("--jobs,-j", *jobs, "episodes run at the same time (worker processes)")
        ->check(CLI::Range(1, 256));
    cmd->add_option("--out", *out, "sweep folder; rerunning on it resumes")->required();
    cmd->callback([=] {
      *run = [=] {
        const ExperimentSpec spec = loadExperiment(*experiment);
        const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
        const bool tty = isatty(fileno(stdout));
        const SweepSummary s = runSweep(spec, *out, *jobs, self, [tty](const std::string& line) {
          if (tty && line.front() == '[') {
            std::printf("\r%s\033[K", line.c_str());
          } else {
            std::printf("%s%s\n", tty ? "\r" : "", line.c_str());
          }
          std::fflush(stdout);
        });
        std::printf("%s%d episodes: %d done (%d already), %d failed; manifest %s/sweep.json\n",
                    tty ? "\n" : "", s.total, s.done, s.skipped, s.failed, out->c_str());
        if (s.failed > 0) {
          throw std::runtime_error(std::to_string(s.failed) +
                                   " episodes failed (see their log.txt); rerun to retry them");
        }
      };
    });
  }
  {
    auto* cmd = app.add_subcommand("report", "tables, plots and snapshots of a sweep folder");
    auto dir = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    cmd->add_option("sweep", *dir, "sweep folder (from foresight sweep)")->required();
    cmd->add_option("--out", *out, "report folder (default: SWEEP/report)");
    cmd->callback([=] {
      *run = [=] {
        const std::filesystem::path o = out->empty() ? std::filesystem::path(*dir) / "report" : std::filesystem::path(*out);
        const std::string md = writeReport(*dir, o);
        std::printf("%s\nwrote %s/{report.md,groups.csv,coverage_over_time.csv,*.png,snapshots/}\n",
                    md.c_str(), o.string().c_str());
      };
    });
  }
}

}  // namespace foresight::cli
