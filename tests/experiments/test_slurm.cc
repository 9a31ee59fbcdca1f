// What the slurm back end reads from Slurm's commands (outputs captured from slurm-wlm 22.05 on
// Debian 12), the `slurm:` section of experiment files, and the command runner.
#include <gtest/gtest.h>

#include "foresight/common/atomic_file.h"
#include "foresight/experiments/experiment.h"
#include "foresight/experiments/slurm.h"
#include "test_paths.h"

namespace foresight {
namespace {

TEST(Slurm, ReadsEveryArrayTaskFromScontrol) {
  // Two tasks ended, one running, the rest pending behind a throttle (one line for the range).
  const std::string text =
      "JobId=15 ArrayJobId=15 ArrayTaskId=3-5%2 ArrayTaskThrottle=2 JobName=foresight-x "
      "JobState=PENDING Reason=JobArrayTaskLimit Dependency=(null) ExitCode=0:0 RunTime=00:00:00\n"
      "JobId=18 ArrayJobId=15 ArrayTaskId=2 JobName=foresight-x JobState=RUNNING Reason=None "
      "ExitCode=0:0 RunTime=00:01:04\n"
      "JobId=17 ArrayJobId=15 ArrayTaskId=1 JobState=TIMEOUT Reason=TimeLimit ExitCode=0:15 "
      "RunTime=1-00:01:21\n"
      "JobId=16 ArrayJobId=15 ArrayTaskId=0 JobState=FAILED Reason=NonZeroExitCode ExitCode=3:0 "
      "RunTime=00:00:07\n"
      "JobId=20 JobName=not-an-array JobState=RUNNING\n";
  const SlurmTasks t = parseScontrolJobs(text);
  ASSERT_EQ(t.size(), 6u);
  for (const char* k : {"15_3", "15_4", "15_5"}) {
    ASSERT_TRUE(t.count(k)) << k;
    EXPECT_EQ(t.at(k).state, "PENDING");
    EXPECT_EQ(t.at(k).reason, "JobArrayTaskLimit");
  }
  EXPECT_EQ(t.at("15_2").state, "RUNNING");
  EXPECT_DOUBLE_EQ(t.at("15_2").run_s, 64);
  EXPECT_EQ(t.at("15_1").state, "TIMEOUT");
  EXPECT_EQ(t.at("15_1").reason, "TimeLimit");
  EXPECT_EQ(t.at("15_1").signal, 15);
  EXPECT_DOUBLE_EQ(t.at("15_1").run_s, 86400 + 81);
  EXPECT_EQ(t.at("15_0").exit_code, 3);
  EXPECT_EQ(t.at("15_0").signal, 0);
  EXPECT_TRUE(slurmStateIsLive("PENDING"));
  EXPECT_TRUE(slurmStateIsLive("COMPLETING"));
  EXPECT_TRUE(slurmStateIsLive("REQUEUED"));
  for (const char* s : {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY"}) {
    EXPECT_FALSE(slurmStateIsLive(s)) << s;
  }
}

TEST(Slurm, ReadsArrayTasksFromSacctAndSkipsSteps) {
  const SlurmTasks t = parseSacct(
      "40_0|COMPLETED|0:0|12\n40_0.batch|COMPLETED|0:0|12\n40_1|CANCELLED by 0|0:15|3\n"
      "40_1.batch|CANCELLED|0:15|3\n40_[2-3]|PENDING|0:0|0\n41|COMPLETED|0:0|1\n");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t.at("40_0").state, "COMPLETED");
  EXPECT_DOUBLE_EQ(t.at("40_0").run_s, 12);
  EXPECT_EQ(t.at("40_1").state, "CANCELLED");
  EXPECT_EQ(t.at("40_1").signal, 15);
  EXPECT_EQ(t.at("40_2").state, "PENDING");
  EXPECT_EQ(t.at("40_3").state, "PENDING");
}

TEST(Slurm, DurationsJobIdsAndMinutes) {
  EXPECT_DOUBLE_EQ(parseSlurmDuration("00:01:21"), 81);
  EXPECT_DOUBLE_EQ(parseSlurmDuration("5:07"), 307);
  EXPECT_DOUBLE_EQ(parseSlurmDuration("2-03"), 2 * 86400 + 3 * 3600);
  EXPECT_DOUBLE_EQ(parseSlurmDuration("1-00:02"), 86400 + 120);
  EXPECT_DOUBLE_EQ(parseSlurmDuration("1-00:00:05"), 86405);
  EXPECT_LT(parseSlurmDuration("UNLIMITED"), 0);
  EXPECT_EQ(parseSbatchJobId("123\n"), "123");
  EXPECT_EQ(parseSbatchJobId("77;cluster\n"), "77");
  EXPECT_THROW(parseSbatchJobId("sbatch: error: Batch job submission failed"), std::runtime_error);
  EXPECT_EQ(slurmMinutes(7200), "120");
  EXPECT_EQ(slurmMinutes(61), "2");
  EXPECT_EQ(slurmMinutes(1), "1");
}

TEST(Slurm, OptionsAreValidatedAndTheCommandLineWins) {
  SlurmOptions file;
  file.partition = "cpu";
  file.time_limit = "2:00:00";
  file.extra_args = {"--qos=short"};
  SlurmOptions cli;
  cli.time_limit = "30";
  cli.extra_args = {"--constraint=avx2"};
  const SlurmOptions o = file.overriddenBy(cli);
  EXPECT_EQ(o.partition, "cpu");
  EXPECT_EQ(o.time_limit, "30");
  EXPECT_EQ(o.extra_args, (std::vector<std::string>{"--qos=short", "--constraint=avx2"}));
  EXPECT_NO_THROW(o.validate("x"));
  for (const char* t : {"90", "1:30", "1:30:00", "2-0", "2-00:30", "2-00:30:00"}) {
    SlurmOptions v;
    v.time_limit = t;
    EXPECT_NO_THROW(v.validate("x")) << t;
  }
  auto message = [](SlurmOptions v) {
    return test::invalidArgumentMessage([&] { v.validate("exp.yaml"); });
  };
  SlurmOptions bad;
  bad.time_limit = "1h";
  EXPECT_NE(message(bad).find("exp.yaml: slurm.time_limit: got '1h'"), std::string::npos) << message(bad);
  bad = {};
  bad.mem = "4 GB";
  EXPECT_NE(message(bad).find("slurm.mem"), std::string::npos);
  bad = {};
  bad.extra_args = {"; rm -rf /"};
  EXPECT_NE(message(bad).find("slurm.extra_args: got '; rm -rf /'"), std::string::npos) << message(bad);
  bad = {};
  bad.extra_args = {"--array=0-3"};
  EXPECT_NE(message(bad).find("--array is set by the sweep itself"), std::string::npos);
}

TEST(Slurm, ExperimentFilesCarryASlurmSection) {
  test::TempDir tmp;
  const std::string head = "approaches: [conventional]\ngain_sets: [conventional]\nscenes:\n"
                           "  - {preset: apartment, seed: 1}\nseeds: [1]\n";
  writeFileAtomic(tmp.path() / "ok.yaml",
                  head + "slurm:\n  partition: cpu\n  account: lab\n  time_limit: \"1:00:00\"\n"
                         "  mem: 4G\n  cpus_per_task: 2\n  max_running: 10\n"
                         "  extra_args: [--qos=short]\n");
  const ExperimentSpec spec = loadExperiment(tmp.path() / "ok.yaml");
  EXPECT_EQ(spec.slurm.partition, "cpu");
  EXPECT_EQ(spec.slurm.account, "lab");
  EXPECT_EQ(spec.slurm.time_limit, "1:00:00");
  EXPECT_EQ(spec.slurm.mem, "4G");
  EXPECT_EQ(spec.slurm.cpus_per_task, 2);
  EXPECT_EQ(spec.slurm.max_running, 10);
  EXPECT_EQ(spec.slurm.extra_args, std::vector<std::string>{"--qos=short"});
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"slurm: {partion: cpu}\n", "partion"},
      {"slurm: {cpus_per_task: 0}\n", "slurm.cpus_per_task: must be >= 1"},
      {"slurm: {time_limit: 2h}\n", "slurm.time_limit: got '2h'"},
      {"slurm: {extra_args: [qos]}\n", "slurm.extra_args: got 'qos'"},
  };
  for (const auto& [section, expected] : bad) {
    writeFileAtomic(tmp.path() / "bad.yaml", head + section);
    const std::string m = test::invalidArgumentMessage([&] { loadExperiment(tmp.path() / "bad.yaml"); });
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << section << " -> " << m;
    EXPECT_NE(m.find(expected), std::string::npos) << section << " -> " << m;
  }
}

TEST(Slurm, CommandsRunFromArgumentVectorsWithoutAShell) {
  const CommandResult r = runCommand({"printf", "%s|%s", "a b", "$(echo no); `x`"});
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_EQ(r.out, "a b|$(echo no); `x`");
  const CommandResult e = runCommand({"sh", "-c", "echo out; echo err >&2; exit 4"});
  EXPECT_EQ(e.exit_status, 4);
  EXPECT_EQ(e.out, "out\n");
  EXPECT_EQ(e.err, "err\n");
  const CommandResult missing = runCommand({"no-such-program-foresight"});
  EXPECT_EQ(missing.exit_status, -1);
  EXPECT_NE(missing.err.find("cannot be started"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace foresight
