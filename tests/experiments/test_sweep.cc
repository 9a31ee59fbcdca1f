// `foresight sweep` and `report` end to end (label `episode`): the CI smoke experiment, and a
// sweep killed mid-way that, restarted, finishes with every episode run to completion once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "foresight/common/atomic_file.h"
#include "test_paths.h"

namespace foresight {
namespace {

nlohmann::json sweepManifest(const std::filesystem::path& dir) {
  return nlohmann::json::parse(readFile(dir / "sweep.json"));
}

int run(const std::string& args, const std::filesystem::path& log, const std::string& env = "") {
  const std::string cmd = env + std::string(FORESIGHT_CLI_PATH) + " " + args + " > " +
                          log.string() + " 2>&1";
  return std::system(cmd.c_str());
}

std::string smoke() { return (test::sourceDir() / "config/experiments/smoke.yaml").string(); }

TEST(Sweep, SmokeExperimentRunsEveryEpisodeAndReports) {
  test::TempDir tmp;
  const auto out = tmp.path() / "sweep";
  // Nothing is written outside --out: a home and a temporary folder of their own stay empty
  // (Mesa's shader cache went to ~/.cache, the report's gnuplot scripts to a shared /tmp).
  const auto home = tmp.path() / "home", tmpdir = tmp.path() / "tmpdir";
  std::filesystem::create_directories(home);
  std::filesystem::create_directories(tmpdir);
  const std::string env = "env -u XDG_CACHE_HOME -u MESA_SHADER_CACHE_DISABLE HOME=" +
                          home.string() + " TMPDIR=" + tmpdir.string() + " ";
  ASSERT_EQ(run("sweep " + smoke() + " --jobs 2 --out " + out.string(), tmp.path() / "sweep.log", env), 0)
      << readFile(tmp.path() / "sweep.log");
  const auto m = sweepManifest(out);
  ASSERT_EQ(m["episodes"].size(), 4u);
  for (const auto& e : m["episodes"]) {
    EXPECT_EQ(e["status"], "done") << e.dump();
    EXPECT_EQ(e["runs"], 1) << e.dump();
    EXPECT_TRUE(std::filesystem::exists(out / e["folder"].get<std::string>() / "log.txt"));
  }
  const std::string log = readFile(tmp.path() / "sweep.log");
  EXPECT_NE(log.find("4/4 (0 failed"), std::string::npos) << log;
  // After the first episode ends the line counts the one started in its place (it said
  // "1 running" while two ran: it was printed before the refill).
  EXPECT_NE(log.find("1/4 (0 failed, 2 running)"), std::string::npos) << log;
  EXPECT_EQ(log.find("1/4 (0 failed, 1 running)"), std::string::npos) << log;
  // Rerunning a finished sweep runs nothing.
  ASSERT_EQ(run("sweep " + smoke() + " --jobs 2 --out " + out.string(), tmp.path() / "again.log"), 0);
  EXPECT_NE(readFile(tmp.path() / "again.log").find("4 of 4 episodes already have valid records"),
            std::string::npos);
  const auto again = sweepManifest(out);
  for (const auto& e : again["episodes"]) EXPECT_EQ(e["runs"], 1) << e.dump();
  ASSERT_EQ(run("report " + out.string(), tmp.path() / "report.log", env), 0)
      << readFile(tmp.path() / "report.log");
  for (const auto& dir : {home, tmpdir}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
      ADD_FAILURE() << "written outside --out: " << e.path();
    }
  }
  const std::string md = readFile(out / "report" / "report.md");
  EXPECT_NE(md.find("| conventional+conventional | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| conservative+conventional | 2 |"), std::string::npos) << md;
  for (const char* f : {"coverage.png", "map_quality.png", "collisions.png", "groups.csv",
                        "snapshots/conventional_conventional_measured.png",
                        "snapshots/conservative_conventional_predicted.png",
                        "snapshots/scene_apartment_1_x0.80.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "report" / f)) << f;
  }
  // Each group's median run has its 3D replay, linked from report.md and index.html (where
  // three.js is installed; otherwise report.md says why there is none).
  if (std::filesystem::exists("/usr/share/javascript/three/three.min.js")) {
    EXPECT_NE(md.find("[3D replay](replays/conventional_conventional/index.html)"), std::string::npos) << md;
    EXPECT_TRUE(std::filesystem::exists(out / "report/replays/conservative_conventional/replay_data.js"));
    EXPECT_NE(readFile(out / "report/index.html").find("replays/conservative_conventional/index.html"),
              std::string::npos);
  } else {
    EXPECT_NE(md.find("(no replay: "), std::string::npos) << md;
  }
}

TEST(Sweep, AKilledSweepResumesAndRunsEachEpisodeToCompletionOnce) {
  test::TempDir tmp;
  const auto out = tmp.path() / "sweep";
  const std::string exe = FORESIGHT_CLI_PATH;
  const std::string log = (tmp.path() / "first.log").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen(log.c_str(), "w", stdout);
    execl(exe.c_str(), exe.c_str(), "sweep", smoke().c_str(), "--jobs", "1", "--out",
          out.string().c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill the sweep (SIGKILL: no clean-up) as soon as one episode has finished.
  const auto t0 = std::chrono::steady_clock::now();
  int done = 0;
  while (done == 0 && std::chrono::steady_clock::now() - t0 < std::chrono::minutes(3)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    try {
      done = 0;
      const auto now = sweepManifest(out);  // kept alive: the loop reads into it
      for (const auto& e : now["episodes"]) done += e["status"] == "done";
    } catch (const std::exception&) {
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_GE(done, 1) << readFile(log);
  const auto before = sweepManifest(out);
  ASSERT_LT(done, 4) << "the sweep finished before it could be killed";
  std::map<std::string, std::filesystem::file_time_type> finished;
  for (const auto& e : before["episodes"]) {
    if (e["status"] == "done") {
      finished[e["id"]] = std::filesystem::last_write_time(out / e["folder"].get<std::string>() / "summary.json");
    }
  }
  // The episode that was running died with the sweep (no orphan keeps writing).
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(run("sweep " + smoke() + " --jobs 2 --out " + out.string(), tmp.path() / "second.log"), 0)
      << readFile(tmp.path() / "second.log");
  const auto after = sweepManifest(out);
  for (const auto& e : after["episodes"]) {
    EXPECT_EQ(e["status"], "done") << e.dump();
    const auto summary = out / e["folder"].get<std::string>() / "summary.json";
    ASSERT_TRUE(std::filesystem::exists(summary));
    if (finished.count(e["id"])) {
      EXPECT_EQ(e["runs"], 1) << e.dump();
      EXPECT_EQ(std::filesystem::last_write_time(summary), finished[e["id"]])
          << e["id"] << " was run again";
    } else {
      EXPECT_LE(e["runs"].get<int>(), 2) << e.dump();
    }
  }
}

TEST(Sweep, CrashedAndHungEpisodesAreRecordedAsFailedAndTheSweepGoesOn) {
  test::TempDir tmp;
  // Second scene: a folder that does not exist, so its episode exits with an error.
  writeFileAtomic(tmp.path() / "crash.yaml",
                  "approaches: [conventional]\ngain_sets: [conventional]\n"
                  "scenes:\n  - {preset: apartment, seed: 1, size_scale: 0.8}\n"
                  "  - {file: no_such_scene}\nseeds: [1]\nduration_s: 4\n");
  const auto out = tmp.path() / "crash";
  EXPECT_NE(run("sweep " + (tmp.path() / "crash.yaml").string() + " --jobs 2 --out " + out.string(),
                tmp.path() / "crash.log"), 0);
  const auto m = sweepManifest(out);
  ASSERT_EQ(m["episodes"].size(), 2u);
  EXPECT_EQ(m["episodes"][0]["status"], "done") << m.dump(2);
  EXPECT_EQ(m["episodes"][1]["status"], "failed") << m.dump(2);
  const std::string reason = m["episodes"][1]["reason"];
  EXPECT_NE(reason.find("exit status 2"), std::string::npos) << reason;
  EXPECT_NE(reason.find("no_such_scene"), std::string::npos) << reason;
  EXPECT_TRUE(std::filesystem::exists(out / "episodes" / m["episodes"][1]["id"].get<std::string>() / "log.txt"));
  EXPECT_NE(readFile(tmp.path() / "crash.log").find("1 failed"), std::string::npos);

  // A hung episode (far longer than its wall-clock limit) is killed and recorded.
  writeFileAtomic(tmp.path() / "hang.yaml",
                  "approaches: [conventional]\ngain_sets: [conventional]\n"
                  "scenes:\n  - {preset: apartment, seed: 1, size_scale: 0.8}\nseeds: [1]\n"
                  "duration_s: 100000\ntimeout_s: 3\n");
  const auto hung = tmp.path() / "hang";
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(run("sweep " + (tmp.path() / "hang.yaml").string() + " --out " + hung.string(),
                tmp.path() / "hang.log"), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60));
  const auto h = sweepManifest(hung);
  EXPECT_EQ(h["episodes"][0]["status"], "failed");
  EXPECT_NE(h["episodes"][0]["reason"].get<std::string>().find("timeout"), std::string::npos)
      << h.dump(2);
}

}  // namespace
}  // namespace foresight
