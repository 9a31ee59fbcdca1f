#pragma once
/// Child processes for sweeps: at most J running at once, each started from an argument vector
/// (exec'd directly, never through a shell), its stdout and stderr in a log file, killed past a
/// wall-clock limit, and killed with the parent (a killed sweep leaves no orphan writing records).
#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace foresight {

/// How one child ended.
struct ProcessExit {
  size_t tag = 0;          ///< the caller's tag from start()
  bool ok = false;         ///< exited with status 0 (and was not killed for its time)
  bool timed_out = false;  ///< killed past its limit
  int exit_status = -1;    ///< when it exited
  int signal = 0;          ///< when a signal ended it
  double wall_s = 0;
  double timeout_s = 0;    ///< its limit

  /// "exit status 3", "killed by signal 9", "timeout: killed after 1m0s"; empty when ok.
  std::string reason() const;
};

class ProcessPool {
 public:
  explicit ProcessPool(int max_running);
  ~ProcessPool();
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  bool full() const { return int(running_.size()) >= max_running_; }
  size_t running() const { return running_.size(); }

  /// Starts `argv` (argv[0] is the executable's path) with stdout and stderr to `log`
  /// (truncated); it is killed once it has run `timeout_s`. Precondition: !full().
  void start(size_t tag, const std::vector<std::string>& argv, const std::filesystem::path& log,
             double timeout_s);

  /// Blocks until a child ends and says how. Precondition: running() > 0.
  ProcessExit waitAny();

 private:
  struct Child {
    size_t tag;
    pid_t pid;
    double started_s, timeout_s;
    bool timed_out;
  };
  double elapsed() const;

  int max_running_;
  std::vector<Child> running_;
  double t0_;
};

/// Whole seconds as "1h2m3s", "4m5s", "6s".
std::string formatDuration(double seconds);

}  // namespace foresight
