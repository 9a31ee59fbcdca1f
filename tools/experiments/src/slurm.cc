#include "foresight/experiments/slurm.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <regex>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace foresight {
namespace {

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

bool allDigits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// "3", "0-3", "2-3,5", "4-9%2" (a throttle): the task indices.
std::vector<long> taskIndices(std::string s) {
  const size_t pct = s.find('%');
  if (pct != std::string::npos) s.resize(pct);
  if (!s.empty() && s.front() == '[' && s.back() == ']') s = s.substr(1, s.size() - 2);
  std::vector<long> out;
  for (const std::string& part : splitOn(s, ',')) {
    const size_t dash = part.find('-');
    if (dash == std::string::npos) {
      if (allDigits(part)) out.push_back(std::stol(part));
      continue;
    }
    const std::string a = part.substr(0, dash), b = part.substr(dash + 1);
    if (!allDigits(a) || !allDigits(b)) continue;
    for (long i = std::stol(a); i <= std::stol(b); ++i) out.push_back(i);
  }
  return out;
}

// "3:0" → exit status 3, signal 0.
void parseExitCode(const std::string& s, SlurmTaskState* t) {
  const size_t colon = s.find(':');
  const std::string a = s.substr(0, colon);
  const std::string b = colon == std::string::npos ? "" : s.substr(colon + 1);
  if (allDigits(a)) t->exit_code = std::stoi(a);
  if (allDigits(b)) t->signal = std::stoi(b);
}

// Reads everything from two pipes until both close.
void drain(int out_fd, int err_fd, std::string* out, std::string* err) {
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* sinks[2] = {out, err};
  int open = 2;
  char buf[4096];
  while (open > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[k]->append(buf, size_t(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open;
      }
    }
  }
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

SlurmOptions SlurmOptions::overriddenBy(const SlurmOptions& cli) const {
  SlurmOptions o = *this;
  if (!cli.partition.empty()) o.partition = cli.partition;
  if (!cli.account.empty()) o.account = cli.account;
  if (!cli.time_limit.empty()) o.time_limit = cli.time_limit;
  if (!cli.mem.empty()) o.mem = cli.mem;
  if (cli.cpus_per_task > 0) o.cpus_per_task = cli.cpus_per_task;
  if (cli.max_running > 0) o.max_running = cli.max_running;
  o.extra_args.insert(o.extra_args.end(), cli.extra_args.begin(), cli.extra_args.end());
  return o;
}

void SlurmOptions::validate(const std::string& where) const {
  auto fail = [&](const std::string& field, const std::string& what) {
    throw std::invalid_argument(where + ": slurm." + field + ": " + what);
  };
  // sbatch --time: minutes, minutes:seconds, hours:minutes:seconds, days-hours,
  // days-hours:minutes, days-hours:minutes:seconds.
  static const std::regex time_re(
      R"(^([0-9]+(:[0-9]+){0,2}|[0-9]+-[0-9]+(:[0-9]+){0,2})$)");
  if (!time_limit.empty() && !std::regex_match(time_limit, time_re)) {
    fail("time_limit", "got '" + time_limit +
                           "', allowed: a Slurm duration (MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, "
                           "D-HH:MM:SS)");
  }
  static const std::regex mem_re(R"(^[0-9]+[KMGT]?$)");
  if (!mem.empty() && !std::regex_match(mem, mem_re)) {
    fail("mem", "got '" + mem + "', allowed: a size such as 4096 (MB), 500M, 4G");
  }
  if (cpus_per_task < 0) fail("cpus_per_task", "must be >= 1");
  if (max_running < 0) fail("max_running", "must be >= 1");
  for (const std::string& a : extra_args) {
    if (a.size() < 2 || a[0] != '-') {
      fail("extra_args", "got '" + a + "', allowed: sbatch options such as --qos=short or "
                         "--constraint=avx2 (one option per element)");
    }
  }
  const auto reserved = {"--array", "--output", "--error", "--job-name", "--parsable", "--wrap"};
  for (const std::string& a : extra_args) {
    for (const char* r : reserved) {
      if (a.rfind(r, 0) == 0) fail("extra_args", std::string(r) + " is set by the sweep itself");
    }
  }
}

std::string slurmMinutes(double seconds) {
  return std::to_string(std::max(1L, long(std::ceil(seconds / 60.0))));
}

CommandResult runCommand(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::logic_error("runCommand: no program");
  int out_pipe[2], err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0) throw std::runtime_error("runCommand: pipe failed");
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    throw std::runtime_error("runCommand: pipe failed");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (std::string& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  CommandResult r;
  if (started != 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    r.err = argv[0] + ": cannot be started (" + std::string(strerror(started)) + ")";
    return r;
  }
  drain(out_pipe[0], err_pipe[0], &r.out, &r.err);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return r;
  }
  if (WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  return r;
}

bool slurmStateIsLive(const std::string& state) {
  static const std::set<std::string> ended = {
      "COMPLETED", "FAILED",   "CANCELLED",     "TIMEOUT", "NODE_FAIL",   "PREEMPTED",
      "BOOT_FAIL", "DEADLINE", "OUT_OF_MEMORY", "REVOKED", "SPECIAL_EXIT"};
  return !state.empty() && ended.count(state) == 0;
}

SlurmTasks parseScontrolJobs(const std::string& text) {
  SlurmTasks out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> kv;
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      const size_t eq = w.find('=');
      if (eq != std::string::npos && !kv.count(w.substr(0, eq))) kv[w.substr(0, eq)] = w.substr(eq + 1);
    }
    if (!kv.count("ArrayJobId") || !kv.count("ArrayTaskId") || !kv.count("JobState")) continue;
    SlurmTaskState t;
    t.state = kv["JobState"];
    t.reason = kv.count("Reason") ? kv["Reason"] : "";
    if (kv.count("ExitCode")) parseExitCode(kv["ExitCode"], &t);
    if (kv.count("RunTime")) t.run_s = std::max(0.0, parseSlurmDuration(kv["RunTime"]));
    for (long i : taskIndices(kv["ArrayTaskId"])) {
      out[kv["ArrayJobId"] + "_" + std::to_string(i)] = t;
    }
  }
  return out;
}

SlurmTasks parseSacct(const std::string& text) {
  SlurmTasks out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitOn(trimmed(line), '|');
    if (f.size() < 3) continue;
    const std::string& id = f[0];
    if (id.find('.') != std::string::npos) continue;  // a step (123_4.batch, 123_4.0)
    const size_t us = id.find('_');
    if (us == std::string::npos || !allDigits(id.substr(0, us))) continue;
    SlurmTaskState t;
    t.state = f[1].substr(0, f[1].find(' '));  // "CANCELLED by 0"
    parseExitCode(f[2], &t);
    if (f.size() > 3 && allDigits(f[3])) t.run_s = std::stod(f[3]);
    t.reason = t.state == "TIMEOUT" ? "TimeLimit" : "";
    for (long i : taskIndices(id.substr(us + 1))) {
      out[id.substr(0, us) + "_" + std::to_string(i)] = t;
    }
  }
  return out;
}

double parseSlurmDuration(const std::string& text) {
  std::string s = text;
  double days = 0;
  const size_t dash = s.find('-');
  if (dash != std::string::npos) {
    if (!allDigits(s.substr(0, dash))) return -1;
    days = std::stod(s.substr(0, dash));
    s = s.substr(dash + 1);
  }
  const std::vector<std::string> parts = splitOn(s, ':');
  if (parts.empty() || parts.size() > 3) return -1;
  double v = 0;
  for (const std::string& p : parts) {
    if (!allDigits(p)) return -1;
    v = v * 60 + std::stod(p);
  }
  if (parts.size() == 2 && dash == std::string::npos) {
    // MM:SS
  } else if (parts.size() == 2) {
    v *= 60;  // D-HH:MM
  } else if (parts.size() == 1 && dash != std::string::npos) {
    v *= 3600;  // D-HH
  }
  return days * 86400 + v;
}

std::string parseSbatchJobId(const std::string& text) {
  const std::string t = trimmed(text);
  const std::string id = t.substr(0, t.find(';'));
  if (!allDigits(id)) {
    throw std::runtime_error("sbatch: expected a job id, got '" + t.substr(0, 200) + "'");
  }
  return id;
}

SlurmTasks querySlurm(const std::set<std::string>& array_job_ids) {
  SlurmTasks out;
  std::vector<std::string> unknown;
  for (const std::string& id : array_job_ids) {
    const CommandResult r = runCommand({"scontrol", "-o", "show", "job", id});
    if (r.exit_status == 0) {
      for (auto& [k, v] : parseScontrolJobs(r.out)) out[k] = v;
    } else if (r.err.find("Invalid job id") != std::string::npos) {
      unknown.push_back(id);  // finished longer ago than the controller's MinJobAge
    } else {
      throw std::runtime_error("scontrol -o show job " + id + " failed (exit status " +
                               std::to_string(r.exit_status) + "): " + trimmed(r.err));
    }
  }
  if (unknown.empty()) return out;
  std::string list;
  for (const std::string& id : unknown) list += (list.empty() ? "" : ",") + id;
  const CommandResult r = runCommand({"sacct", "--parsable2", "--noheader", "--jobs", list,
                                      "--format=JobID,State,ExitCode,ElapsedRaw"});
  if (r.exit_status == 0) {
    for (auto& [k, v] : parseSacct(r.out)) out.emplace(k, v);
  }
  return out;  // accounting off (sacct fails): those jobs are unknown
}

}  // namespace foresight
