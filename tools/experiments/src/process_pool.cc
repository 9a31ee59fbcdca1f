#include "foresight/experiments/process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace foresight {
namespace {

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string formatDuration(double seconds) {
  const long t = std::lround(std::max(0.0, seconds));
  std::ostringstream o;
  if (t >= 3600) o << t / 3600 << "h";
  if (t >= 60) o << (t % 3600) / 60 << "m";
  o << t % 60 << "s";
  return o.str();
}

std::string ProcessExit::reason() const {
  if (ok) return "";
  if (timed_out) return "timeout: killed after " + formatDuration(timeout_s);
  if (signal != 0) return "killed by signal " + std::to_string(signal);
  return "exit status " + std::to_string(exit_status);
}

ProcessPool::ProcessPool(int max_running) : max_running_(max_running), t0_(nowS()) {
  if (max_running < 1) throw std::invalid_argument("--jobs: must be at least 1");
}

ProcessPool::~ProcessPool() {
  // Children die with the pool's owner (PR_SET_PDEATHSIG); one left here is killed and reaped.
  for (const Child& c : running_) {
    kill(c.pid, SIGKILL);
    waitpid(c.pid, nullptr, 0);
  }
}

double ProcessPool::elapsed() const { return nowS() - t0_; }

void ProcessPool::start(size_t tag, const std::vector<std::string>& argv,
                        const std::filesystem::path& log, double timeout_s) {
  if (full()) throw std::logic_error("ProcessPool::start: the pool is full");
  if (argv.empty()) throw std::logic_error("ProcessPool::start: no executable");
  // Everything the child needs is prepared before fork: after it, only async-signal-safe calls.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log_path = log.string();
  const pid_t parent = getpid();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("sweep: fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(125);
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execv(args[0], args.data());
    _exit(127);
  }
  running_.push_back({tag, pid, elapsed(), timeout_s, false});
}

ProcessExit ProcessPool::waitAny() {
  if (running_.empty()) throw std::logic_error("ProcessPool::waitAny: nothing is running");
  for (;;) {
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done <= 0) {
      for (Child& c : running_) {
        if (!c.timed_out && elapsed() - c.started_s > c.timeout_s) {
          kill(c.pid, SIGKILL);
          c.timed_out = true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = std::find_if(running_.begin(), running_.end(),
                                 [&](const Child& c) { return c.pid == done; });
    if (it == running_.end()) continue;  // not one of ours
    ProcessExit e;
    e.tag = it->tag;
    e.wall_s = elapsed() - it->started_s;
    e.timed_out = it->timed_out;
    if (WIFEXITED(status)) e.exit_status = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
    e.ok = !e.timed_out && WIFEXITED(status) && e.exit_status == 0;
    e.timeout_s = it->timeout_s;
    running_.erase(it);
    return e;
  }
}

}  // namespace foresight
