// `foresight sweep --backend slurm` against a real single-node Slurm (label `slurm`): each test
// starts a private cluster (scripts/slurm_local.sh: its own munged, slurmctld and slurmd, on
// ports of their own) and stops it by its pid files after. Where Slurm cannot start here (not
// root, slurm-wlm or munge missing) the tests skip with the reason, unless
// FORESIGHT_REQUIRE_SLURM is set — as .ci/run does — which makes that a failure.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "foresight/common/atomic_file.h"
#include "test_paths.h"

namespace foresight {
namespace {

nlohmann::json manifest(const std::filesystem::path& dir) {
  return nlohmann::json::parse(readFile(dir / "sweep.json"));
}

int run(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = std::string(FORESIGHT_CLI_PATH) + " " + args + " > " + log.string() + " 2>&1";
  return std::system(cmd.c_str());
}

class SlurmSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    const bool required = std::getenv("FORESIGHT_REQUIRE_SLURM") != nullptr;
    std::string why;
    if (geteuid() != 0) why = "not root (slurmd starts jobs as their user)";
    for (const char* tool : {"slurmctld", "slurmd", "munged", "sbatch"}) {
      if (why.empty() && std::system(("command -v " + std::string(tool) + " > /dev/null").c_str()) != 0) {
        why = std::string(tool) + " not installed (scripts/setup.sh installs slurm-wlm and munge)";
      }
    }
    const auto log = cluster_.path() / "start.log";
    if (why.empty()) {
      const std::string cmd = "bash " + (test::sourceDir() / "scripts/slurm_local.sh").string() +
                              " start " + cluster_.path().string() + " > " + log.string() + " 2>&1";
      if (std::system(cmd.c_str()) != 0) why = "scripts/slurm_local.sh start failed: " + readFile(log);
      started_ = true;
    }
    if (!why.empty()) {
      if (required) FAIL() << "FORESIGHT_REQUIRE_SLURM is set but Slurm cannot start: " << why;
      GTEST_SKIP() << "Slurm cannot start here: " << why;
    }
    setenv("SLURM_CONF", (cluster_.path() / "slurm.conf").c_str(), 1);
  }
  void TearDown() override {
    if (!started_) return;
    // Jobs first (a stopped slurmd leaves its steps running), then the daemons.
    std::system("scancel --user=root > /dev/null 2>&1");
    for (int i = 0; i < 50 && std::system("test -z \"$(squeue --noheader 2>/dev/null)\"") != 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    std::system(("bash " + (test::sourceDir() / "scripts/slurm_local.sh").string() + " stop " +
                 cluster_.path().string() + " > /dev/null 2>&1").c_str());
    unsetenv("SLURM_CONF");
  }

  // An experiment of `seeds` conventional episodes on the smoke test's house.
  std::filesystem::path experiment(const std::string& name, int seeds, double duration_s,
                                   const std::string& extra = "") {
    std::string list;
    for (int s = 1; s <= seeds; ++s) list += (s > 1 ? ", " : "") + std::to_string(s);
    const auto file = tmp_.path() / (name + ".yaml");
    writeFileAtomic(file, "name: " + name + "\nbase_config: " +
                              (test::sourceDir() / "config/default.yaml").string() +
                              "\nconfig:\n  ssc: {model: unet2d, weights: " +
                              (test::sourceDir() / "models/unet2d.pt").string() +
                              ", num_threads: 1}\napproaches: [conventional]\n"
                              "gain_sets: [conventional]\nscenes:\n"
                              "  - {preset: apartment, seed: 1, size_scale: 0.8}\nseeds: [" + list +
                              "]\nduration_s: " + std::to_string(duration_s) + "\n" + extra);
    return file;
  }

  // Polls `--status` until `pred` holds of sweep.json (or a minute passes).
  bool statusUntil(const std::filesystem::path& exp, const std::filesystem::path& out,
                   const std::function<bool(const nlohmann::json&)>& pred) {
    for (int i = 0; i < 240; ++i) {
      if (run("sweep " + exp.string() + " --backend slurm --status --out " + out.string(),
              tmp_.path() / "status.log") == 0 && pred(manifest(out))) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return false;
  }

  test::TempDir cluster_, tmp_;
  bool started_ = false;
};

TEST_F(SlurmSweep, TheSmokeExperimentGivesTheLocalBackendsRecords) {
  const std::string smoke = (test::sourceDir() / "config/experiments/smoke.yaml").string();
  const auto local = tmp_.path() / "local", slurm = tmp_.path() / "slurm";
  ASSERT_EQ(run("sweep " + smoke + " --jobs 2 --out " + local.string(), tmp_.path() / "local.log"), 0)
      << readFile(tmp_.path() / "local.log");
  ASSERT_EQ(run("sweep " + smoke + " --backend slurm --wait --poll 0.5 --out " + slurm.string(),
                tmp_.path() / "slurm.log"), 0)
      << readFile(tmp_.path() / "slurm.log");
  const auto m = manifest(slurm);
  EXPECT_EQ(m["backend"], "slurm");
  ASSERT_EQ(m["episodes"].size(), 4u);
  std::set<std::string> tasks;
  for (const auto& e : m["episodes"]) {
    EXPECT_EQ(e["status"], "done") << e.dump();
    EXPECT_EQ(e["runs"], 1) << e.dump();
    EXPECT_EQ(e["slurm_state"], "COMPLETED") << e.dump();
    tasks.insert(e["slurm_job"].get<std::string>());
    const auto a = local / e["folder"].get<std::string>(), b = slurm / e["folder"].get<std::string>();
    // Everything but timing.json (wall-clock) is the same record, byte for byte.
    for (const char* f : {"summary.json", "metrics.csv", "decisions.csv", "collisions.csv",
                          "trajectory.csv", "config.yaml"}) {
      EXPECT_EQ(readFile(a / f), readFile(b / f)) << e["id"] << ": " << f;
    }
    EXPECT_TRUE(std::filesystem::exists(b / "log.txt"));
  }
  EXPECT_EQ(tasks.size(), 4u) << "one array task per episode";
  // A finished sweep submits nothing, and `report` reads the folder as it reads a local one.
  ASSERT_EQ(run("sweep " + smoke + " --backend slurm --out " + slurm.string(), tmp_.path() / "again.log"), 0);
  EXPECT_NE(readFile(tmp_.path() / "again.log").find("nothing to submit"), std::string::npos)
      << readFile(tmp_.path() / "again.log");
  for (const auto& e : manifest(slurm)["episodes"]) EXPECT_EQ(e["runs"], 1) << e.dump();
  ASSERT_EQ(run("report " + slurm.string(), tmp_.path() / "report.log"), 0)
      << readFile(tmp_.path() / "report.log");
  EXPECT_NE(readFile(slurm / "report/report.md").find("| conservative+conventional | 2 |"),
            std::string::npos);
}

TEST_F(SlurmSweep, ACancelledEpisodeIsRecordedFailedAndARerunFinishesOnlyIt) {
  const auto exp = experiment("cancel", 2, 20);
  const auto out = tmp_.path() / "sweep";
  ASSERT_EQ(run("sweep " + exp.string() + " --backend slurm --out " + out.string(), tmp_.path() / "submit.log"), 0)
      << readFile(tmp_.path() / "submit.log");
  // A second submission while the array is queued or running is refused, and changes nothing.
  EXPECT_NE(run("sweep " + exp.string() + " --backend slurm --out " + out.string(), tmp_.path() / "second.log"), 0);
  EXPECT_NE(readFile(tmp_.path() / "second.log").find("nothing submitted"), std::string::npos)
      << readFile(tmp_.path() / "second.log");
  // Nor does the local back end run the folder's episodes beside Slurm.
  EXPECT_NE(run("sweep " + exp.string() + " --out " + out.string(), tmp_.path() / "local.log"), 0);
  EXPECT_NE(readFile(tmp_.path() / "local.log").find("on Slurm (task "), std::string::npos)
      << readFile(tmp_.path() / "local.log");
  const std::string victim = manifest(out)["episodes"][1]["slurm_job"];
  ASSERT_TRUE(statusUntil(exp, out, [](const nlohmann::json& m) {
    return m["episodes"][1]["slurm_state"] == "RUNNING";
  })) << manifest(out).dump(2);
  ASSERT_EQ(std::system(("scancel " + victim).c_str()), 0);
  ASSERT_TRUE(statusUntil(exp, out, [](const nlohmann::json& m) {
    return m["episodes"][1]["status"] == "failed";
  })) << manifest(out).dump(2);
  {
    const auto e = manifest(out)["episodes"][1];
    EXPECT_EQ(e["slurm_state"], "CANCELLED");
    EXPECT_NE(e["reason"].get<std::string>().find("Slurm CANCELLED"), std::string::npos) << e.dump();
  }
  // Follow the survivor (the sweep then exits non-zero: one episode failed), then rerun: only
  // the cancelled episode is submitted again.
  EXPECT_NE(run("sweep " + exp.string() + " --backend slurm --status --wait --poll 0.5 --out " + out.string(),
                tmp_.path() / "follow.log"), 0);
  EXPECT_NE(readFile(tmp_.path() / "follow.log").find("1 done, 1 failed"), std::string::npos)
      << readFile(tmp_.path() / "follow.log");
  const auto first = manifest(out);
  ASSERT_EQ(first["episodes"][0]["status"], "done") << first.dump(2);
  const auto kept = out / "episodes" / first["episodes"][0]["id"].get<std::string>() / "summary.json";
  const auto kept_time = std::filesystem::last_write_time(kept);
  ASSERT_EQ(run("sweep " + exp.string() + " --backend slurm --wait --poll 0.5 --out " + out.string(),
                tmp_.path() / "rerun.log"), 0)
      << readFile(tmp_.path() / "rerun.log");
  EXPECT_NE(readFile(tmp_.path() / "rerun.log").find("(1 tasks)"), std::string::npos)
      << readFile(tmp_.path() / "rerun.log");
  const auto m = manifest(out);
  EXPECT_EQ(m["episodes"][0]["runs"], 1);
  EXPECT_EQ(m["episodes"][0]["slurm_job"], first["episodes"][0]["slurm_job"]);
  EXPECT_EQ(m["episodes"][1]["runs"], 2);
  EXPECT_EQ(m["episodes"][1]["status"], "done") << m.dump(2);
  EXPECT_NE(m["episodes"][1]["slurm_job"], victim);
  EXPECT_EQ(std::filesystem::last_write_time(kept), kept_time) << "a finished episode ran again";
}

TEST_F(SlurmSweep, AnEpisodePastItsTimeLimitIsRecordedAsTimedOut) {
  // Slurm's smallest limit is a minute; this episode needs several.
  const auto exp = experiment("limit", 1, 3000, "slurm: {time_limit: \"1\"}\n");
  const auto out = tmp_.path() / "sweep";
  EXPECT_NE(run("sweep " + exp.string() + " --backend slurm --wait --poll 1 --out " + out.string(),
                tmp_.path() / "wait.log"), 0);
  const auto e = manifest(out)["episodes"][0];
  EXPECT_EQ(e["status"], "failed") << e.dump();
  EXPECT_EQ(e["slurm_state"], "TIMEOUT") << e.dump();
  EXPECT_NE(e["reason"].get<std::string>().find("Slurm TIMEOUT (TimeLimit)"), std::string::npos) << e.dump();
  EXPECT_GE(e["wall_s"].get<double>(), 60.0) << e.dump();
  EXPECT_NE(readFile(tmp_.path() / "wait.log").find("1 failed"), std::string::npos);
}

}  // namespace
}  // namespace foresight
