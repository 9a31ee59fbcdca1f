// The bad-input suite (issue 21): one fixture per class of hostile input, each made by the test,
// run through the `foresight` executable as a user would. Every case must exit with status 2, name
// the file (or argument) and the field in its message, and leave the --out folder exactly as it
// was: an old result (keep.txt) intact and nothing new, not even a temporary file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>

#include "cli/cli_runner.h"
#include "foresight/common/atomic_file.h"
#include "foresight/mapping/map_serialization.h"
#include "test_paths.h"

namespace foresight {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    files[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? readFile(e.path()) : "<dir>";
  }
  return files;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture: '" << from << "' not found";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

struct Case {
  std::string name;
  std::function<std::string(const fs::path& dir, const fs::path& out)> make;  // returns the args
  std::vector<std::string> expected;  // substrings of the message (file, field, what is allowed)
};

class BadInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = new test::TempDir();
    // One generated apartment, copied into each fixture that edits a scene.
    const auto r = test::runCli("scene generate --preset apartment --seed 2 --out " +
                                (base_->path() / "apartment").string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete base_;
    base_ = nullptr;
  }
  static fs::path sceneCopy(const fs::path& dir) {
    fs::copy(base_->path() / "apartment", dir / "scene", fs::copy_options::recursive);
    return dir / "scene";
  }
  static test::TempDir* base_;
};
test::TempDir* BadInputs::base_ = nullptr;

std::string binaryPlyHeader(const std::string& counts) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex " + counts +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header\n";
}

// A scene folder whose scene.yaml names `mesh` (written with `bytes`) instead of scene.obj.
fs::path sceneWithMesh(const fs::path& scene, const std::string& mesh, const std::string& bytes) {
  write(scene / "scene.yaml", replaced(readFile(scene / "scene.yaml"), "mesh: scene.obj", "mesh: " + mesh));
  write(scene / mesh, bytes);
  return scene;
}

TEST_F(BadInputs, EachClassExitsTwoNamingFileAndFieldAndLeavesOutUntouched) {
  const std::string experiment_head =
      "approaches: [conventional]\ngain_sets: [conventional]\nduration_s: 5\n";
  const std::vector<Case> cases = {
      // ---- meshes
      {"ply truncated",
       [&](const fs::path& d, const fs::path& o) {
         std::string body(9 * 4, '\0');
         return "explore --duration 1 --scene " +
                sceneWithMesh(sceneCopy(d), "m.ply", binaryPlyHeader("3") + body).string() +
                " --out " + o.string();
       },
       {"m.ply: ", "truncated"}},
      {"ply header that hung assimp",
       [&](const fs::path& d, const fs::path& o) {
         return "render --scene " +
                sceneWithMesh(sceneCopy(d), "m.ply", "ply\nformat binary_little_endian 1.0\nelem").string() +
                " --out " + o.string();
       },
       {"m.ply: no 'end_header' line"}},
      {"ply index out of range",
       [&](const fs::path& d, const fs::path& o) {
         std::string body(9 * 4, '\0');
         body += std::string(1, '\3');
         const int idx[3] = {0, 1, 70000};
         body.append(reinterpret_cast<const char*>(idx), 12);
         return "explore --duration 1 --scene " +
                sceneWithMesh(sceneCopy(d), "m.ply", binaryPlyHeader("3") + body).string() +
                " --out " + o.string();
       },
       {"m.ply: ", "face 0 indexes vertex 70000, outside [0, 2]"}},
      {"obj coordinate past the limit",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "big.obj", "o crate\nv 0 0 0\nv 1 0 0\nv 1e30 1 0\nf 1 2 3\n");
         write(d / "big.json", R"({"objects": {"crate": "objects"}})");
         return "scene import " + (d / "big.obj").string() + " --labels " +
                (d / "big.json").string() + " --out " + o.string();
       },
       {"big.obj: object 'crate': vertex 2 lies farther than 10000 m"}},
      // ---- labels and scene files
      {"labels key written twice",
       [&](const fs::path& d, const fs::path&) {
         const fs::path s = sceneCopy(d);
         write(s / "labels.json", replaced(readFile(s / "labels.json"), "\"objects\": {",
                                           "\"objects\": {\"floor\": \"wall\","));
         return "scene info " + s.string();
       },
       {"labels.json: objects.floor: the key is written twice"}},
      {"labels colour out of range",
       [&](const fs::path& d, const fs::path&) {
         const fs::path s = sceneCopy(d);
         const std::string labels = readFile(s / "labels.json");
         const size_t at = labels.find("\"color\": [");
         std::string bad = labels;
         bad.replace(at, bad.find(']', at) + 1 - at, "\"color\": [12, 256, 0]");
         write(s / "labels.json", bad);
         return "scene info " + s.string();
       },
       {"labels.json: objects.", ".color: expected [r, g, b] integers in [0, 255]"}},
      {"door joining no room",
       [&](const fs::path& d, const fs::path&) {
         const fs::path s = sceneCopy(d);
         std::string yaml = readFile(s / "scene.yaml");
         const size_t at = yaml.find("room_b: ");
         yaml.replace(at, yaml.find('\n', at) - at, "room_b: 40");
         write(s / "scene.yaml", yaml);
         return "scene info " + s.string();
       },
       {"scene.yaml: ", "doors[0]: joins room 40, allowed: -1 (outside) to"}},
      // ---- configs and arguments
      {"config section written twice",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "c.yaml", "camera:\n  max_depth_m: 5\nseed: 3\ncamera:\n  max_depth_m: 9\n");
         return "explore --config " + (d / "c.yaml").string() + " --duration 1 --out " + o.string();
       },
       {"c.yaml: camera: key written twice (lines 1 and 4)"}},
      {"camera mounted far outside the vehicle",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "c.yaml", "camera:\n  mount_position_m: [1e308, 0, 0]\n");
         return "explore --config " + (d / "c.yaml").string() + " --duration 1 --out " + o.string();
       },
       {"c.yaml: ", "camera.mount_position_m"}},
      {"negative seed",
       [&](const fs::path&, const fs::path& o) { return "explore --seed -1 --duration 1 --out " + o.string(); },
       {"--seed"}},
      {"model none where a network is needed",
       [&](const fs::path&, const fs::path& o) {
         return "eval-ssc --model none --weights x.pt --out " + o.string();
       },
       {"--model"}},
      // ---- episodes that cannot be valid
      {"start pose touching a wall",
       [&](const fs::path& d, const fs::path& o) {
         const fs::path s = sceneCopy(d);
         std::string yaml = readFile(s / "scene.yaml");
         // The first room's interior starts at its wall face: a start there touches the wall.
         const size_t rooms = yaml.find("rooms:");
         const size_t lo = yaml.find("min: [", rooms) + 6;
         const double x = std::stod(yaml.substr(lo));
         const size_t hi = yaml.find("max: [", rooms) + 6;
         const double y0 = std::stod(yaml.substr(yaml.find(',', lo) + 1));
         const double y1 = std::stod(yaml.substr(yaml.find(',', hi) + 1));
         const size_t p = yaml.find("position_m: [");
         yaml.replace(p, yaml.find(']', p) + 1 - p,
                      "position_m: [" + std::to_string(x + 0.02) + ", " +
                          std::to_string(0.5 * (y0 + y1)) + ", 1.2]");
         write(s / "scene.yaml", yaml);
         return "explore --duration 1 --scene " + s.string() + " --out " + o.string();
       },
       {"scene: start position (", ") m: lies in an occupied voxel"}},
      {"map build on a scene without rooms",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "box.obj", "o crate\nv 0 0 0\nv 4 0 0\nv 0 4 0\nv 0 0 3\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
         write(d / "box.json", R"({"objects": {"crate": "objects"}})");
         EXPECT_EQ(test::runCli("scene import " + (d / "box.obj").string() + " --labels " +
                                (d / "box.json").string() + " --start 3.5 3.5 2.5 --out " +
                                (d / "box").string())
                       .code,
                   0);
         return "map build --scene " + (d / "box").string() + " --frames 2 --out " + o.string();
       },
       {"box: has no rooms"}},
      // ---- weight files
      {"weight file with a changed byte",
       [&](const fs::path& d, const fs::path& o) {
         std::string w = readFile(test::sourceDir() / "models/unet2d.pt");
         w[w.size() / 2] ^= 0x10;
         write(d / "w.pt", w);
         return "explore --approach conservative --model unet2d --weights " + (d / "w.pt").string() +
                " --duration 1 --out " + o.string();
       },
       {"w.pt: damaged weight file (zip archive): entry '", "fails its CRC-32 check"}},
      {"weight file that is a folder",
       [&](const fs::path& d, const fs::path& o) {
         fs::create_directories(d / "w.pt");
         return "explore --approach conservative --model unet2d --weights " + (d / "w.pt").string() +
                " --duration 1 --out " + o.string();
       },
       {"w.pt: is a folder, expected a weight file"}},
      // ---- map files
      {"map file with a valid checksum and a NaN voxel",
       [&](const fs::path& d, const fs::path&) {
         EXPECT_EQ(test::runCli("map build --preset apartment --frames 1 --out " + (d / "m").string()).code, 0);
         std::string b = readFile(d / "m" / "measured_map.fsmap");
         const float nan = std::nanf("");
         std::memcpy(b.data() + 8 + 4 + 32 + 8 + 12, &nan, 4);  // block 0, voxel 0: distance
         const uint64_t h = fnv1a64(b.data(), b.size() - 8);
         std::memcpy(b.data() + b.size() - 8, &h, 8);
         write(d / "nan.fsmap", b);
         return "map info " + (d / "nan.fsmap").string();
       },
       {"nan.fsmap: block 0 (", "voxel 0: distance nan"}},
      // ---- experiments and sweep folders
      {"experiment with two episodes in one folder",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "e.yaml", experiment_head + "scenes: [{preset: apartment, seed: 2}]\nseeds: [1, 1]\n");
         return "sweep " + (d / "e.yaml").string() + " --out " + o.string();
       },
       {"e.yaml: ", "two episodes would share the record folder"}},
      {"variant name with a line break",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "e.yaml", experiment_head + "scenes: [{preset: apartment}]\nseeds: [1]\n"
                             "variants:\n  - {name: \"a\\nsystem('touch x')\"}\n");
         return "sweep " + (d / "e.yaml").string() + " --out " + o.string();
       },
       {"e.yaml: variants[0].name: got '"}},
      {"sweep folder with a corrupted sweep.json",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "e.yaml", experiment_head + "scenes: [{preset: apartment}]\nseeds: [1]\n");
         write(o / "sweep.json", "{\"episodes\": [{\"id\": ");  // a sweep cut off mid-write
         return "sweep " + (d / "e.yaml").string() + " --out " + o.string();
       },
       {"sweep.json: "}},
      {"report on a record with a damaged metrics.csv",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "s" / "sweep.json",
               R"({"episodes": [{"id": "a", "approach": "conventional", "gain_set": "conventional", )"
               R"("scene": "h", "seed": 1, "status": "done", "folder": "episodes/a"}]})");
         write(d / "s/episodes/a/summary.json",
               R"({"sim_time_s": 1, "path_length_m": 1, "collisions": 0, "coverage_over_time": []})");
         write(d / "s/episodes/a/metrics.csv", "time_s,map,coverage\n0.0,measured,zero\n");
         return "report " + (d / "s").string() + " --out " + o.string();
       },
       {"metrics.csv: row 2, column coverage: 'zero' is not a number"}},
      {"report with a baseline group that is not APPROACH:GAIN_SET",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "s" / "sweep.json", R"({"episodes": []})");
         return "report " + (d / "s").string() + " --baseline conventional --out " + o.string();
       },
       {"--baseline: expected APPROACH:GAIN_SET", "got 'conventional'"}},
      {"report with a baseline folder that holds no run of the group",
       [&](const fs::path& d, const fs::path& o) {
         const std::string entry =
             R"({"episodes": [{"id": "a", "approach": "conventional", "gain_set": "conventional", )"
             R"("scene": "h", "seed": 1, "status": "done", "folder": "episodes/a"}]})";
         for (const char* s : {"s", "b"}) {
           write(d / s / "sweep.json", entry);
           write(d / s / "episodes/a/summary.json",
                 R"({"sim_time_s": 1, "path_length_m": 1, "collisions": 0, "coverage_over_time": []})");
           write(d / s / "episodes/a/metrics.csv", "time_s,map,coverage\n");
         }
         return "report " + (d / "s").string() + " --baseline-from " + (d / "b").string() +
                " --baseline conservative:ssc --out " + o.string();
       },
       {"b/sweep.json: no finished run of conservative+ssc to pair with"}},
      // ---- the Slurm back end
      {"experiment with a time limit Slurm cannot read",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "e.yaml", experiment_head + "scenes:\n  - {preset: apartment, seed: 1}\n"
                             "seeds: [1]\nslurm: {time_limit: 2h}\n");
         return "sweep " + (d / "e.yaml").string() + " --backend slurm --out " + o.string();
       },
       {"e.yaml: slurm.time_limit: got '2h'", "Slurm duration"}},
      {"a Slurm option with the local back end",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "e.yaml", experiment_head + "scenes:\n  - {preset: apartment, seed: 1}\nseeds: [1]\n");
         return "sweep " + (d / "e.yaml").string() + " --wait --out " + o.string();
       },
       {"--wait", "only with --backend slurm"}},
      {"sweep-task outside a Slurm array task",
       [&](const fs::path& d, const fs::path& o) {
         write(d / "tasks.txt", "a\n");
         return "sweep-task --out " + o.string() + " --tasks " + (d / "tasks.txt").string();
       },
       {"SLURM_ARRAY_TASK_ID is not set"}},
      // ---- dataset options
      {"dataset preset scale that is not a number",
       [&](const fs::path&, const fs::path& o) {
         return "dataset --presets large_flat house:big --scenes 1 --out " + o.string();
       },
       {"--presets: 'house:big'", "must be a number"}},
      {"dataset preset scale outside the generator's range",
       [&](const fs::path&, const fs::path& o) {
         return "dataset --presets house:3 --scenes 1 --out " + o.string();
       },
       {"dataset.size_scales", "size_scale"}},
      {"dataset doorway share above 1",
       [&](const fs::path&, const fs::path& o) {
         return "dataset --doorway-fraction 1.5 --scenes 1 --out " + o.string();
       },
       {"viewpoints.doorway_fraction"}},
      // ---- outputs
      {"--out under a file",
       [&](const fs::path& d, const fs::path&) {
         write(d / "file", "x");
         return "explore --duration 900 --out " + (d / "file" / "ep").string();
       },
       {"--out: ", "cannot take the record"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    write(out / "keep.txt", "an earlier result");
    fs::create_directories(tmp.path() / "fixture");
    const std::string args = c.make(tmp.path() / "fixture", out);  // may leave old results in out
    const auto before = snapshot(out);
    const auto r = test::runCli(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    for (const std::string& s : c.expected) {
      EXPECT_NE(r.output.find(s), std::string::npos) << "expected '" << s << "' in:\n" << r.output;
    }
    EXPECT_EQ(snapshot(out), before) << "the --out folder changed";
  }
}

// A record already in --out is refused without --force, and kept.
TEST_F(BadInputs, AnEarlierRecordIsNotOverwrittenWithoutForce) {
  test::TempDir tmp;
  const fs::path out = tmp.path() / "ep";
  write(out / "summary.json", "{\"outcome\": \"completed\"}\n");
  write(out / "metrics.csv", "old\n");
  const auto before = snapshot(out);
  const auto r = test::runCli("explore --duration 1 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out: " + out.string() + " already holds a record (summary.json)"),
            std::string::npos) << r.output;
  EXPECT_EQ(snapshot(out), before);
}

}  // namespace
}  // namespace foresight
