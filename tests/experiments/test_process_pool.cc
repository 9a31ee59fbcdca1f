// The sweep's process pool: arguments reach the child verbatim (no shell), output lands in the
// log, and exits, signals and time limits are reported as they happened.
#include <gtest/gtest.h>

#include <signal.h>

#include <set>

#include "foresight/common/atomic_file.h"
#include "foresight/experiments/process_pool.h"
#include "test_paths.h"

namespace foresight {
namespace {

TEST(ProcessPool, ArgumentsReachTheChildVerbatimAndItsOutputTheLog) {
  test::TempDir tmp;
  ProcessPool pool(1);
  // Shell metacharacters in an argument stay text: nothing is run, nothing is expanded.
  const std::string arg = "a b; touch " + (tmp.path() / "pwned").string() + " $HOME `x`";
  pool.start(7, {"/bin/echo", arg}, tmp.path() / "log.txt", 30.0);
  EXPECT_TRUE(pool.full());
  const ProcessExit e = pool.waitAny();
  EXPECT_EQ(e.tag, 7u);
  EXPECT_TRUE(e.ok);
  EXPECT_EQ(e.reason(), "");
  EXPECT_EQ(readFile(tmp.path() / "log.txt"), arg + "\n");
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "pwned"));
}

TEST(ProcessPool, ExitStatusSignalAndTimeoutAreReported) {
  test::TempDir tmp;
  ProcessPool pool(3);
  pool.start(0, {"/bin/sh", "-c", "echo failing >&2; exit 3"}, tmp.path() / "a.txt", 30.0);
  pool.start(1, {"/bin/sh", "-c", "kill -9 $$"}, tmp.path() / "b.txt", 30.0);
  pool.start(2, {"/bin/sleep", "30"}, tmp.path() / "c.txt", 0.3);
  EXPECT_TRUE(pool.full());
  std::set<size_t> seen;
  for (int i = 0; i < 3; ++i) {
    const ProcessExit e = pool.waitAny();
    seen.insert(e.tag);
    EXPECT_FALSE(e.ok) << e.tag;
    if (e.tag == 0) {
      EXPECT_EQ(e.exit_status, 3);
      EXPECT_EQ(e.reason(), "exit status 3");
      EXPECT_EQ(readFile(tmp.path() / "a.txt"), "failing\n");
    } else if (e.tag == 1) {
      EXPECT_EQ(e.signal, SIGKILL);
      EXPECT_EQ(e.reason(), "killed by signal 9");
    } else {
      EXPECT_TRUE(e.timed_out);
      EXPECT_GE(e.wall_s, 0.3);
      EXPECT_LT(e.wall_s, 25.0);
      EXPECT_EQ(e.reason(), "timeout: killed after 0s");
    }
  }
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_EQ(pool.running(), 0u);
  // A missing executable is the child's exit 127, not a crash of the pool's owner.
  pool.start(9, {(tmp.path() / "no_such_program").string()}, tmp.path() / "d.txt", 30.0);
  EXPECT_EQ(pool.waitAny().exit_status, 127);
}

TEST(ProcessPool, FormatsDurationsAsTheSweepPrintsThem) {
  EXPECT_EQ(formatDuration(5.4), "5s");
  EXPECT_EQ(formatDuration(65), "1m5s");
  EXPECT_EQ(formatDuration(3600 + 120 + 3), "1h2m3s");
  EXPECT_EQ(formatDuration(-2), "0s");
}

}  // namespace
}  // namespace foresight
