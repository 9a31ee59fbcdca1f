// An error in each kind of YAML file a user writes (config, experiment, training config,
// scene.yaml) exits non-zero with a message naming the file and the exact key path as written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_runner.h"
#include "foresight/common/atomic_file.h"
#include "test_paths.h"

namespace foresight {
namespace {

// The command fails with exit status 2 and its output names `file: key_path`.
void expectNamed(const std::string& args, const std::filesystem::path& file,
                 const std::string& key_path) {
  const test::CliResult r = test::runCli(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(file.string() + ": " + key_path + ":"), std::string::npos)
      << "expected '" << file.string() << ": " << key_path << ":' in\n" << r.output;
}

TEST(YamlErrors, AConfigErrorNamesTheNestedKeyTheUserWrote) {
  test::TempDir tmp;
  const auto cfg = tmp.path() / "bad.yaml";
  const std::string explore = "explore --config " + cfg.string() + " --out " +
                              (tmp.path() / "ep").string();
  // Out of range: validated by the planner, named as written (not a key of another nesting).
  writeFileAtomic(cfg, "planner:\n  traversability:\n    safety_margin_m: 5\n");
  expectNamed(explore, cfg, "planner.traversability.safety_margin_m");
  // The old flat key is refused as unknown, naming where it was found.
  writeFileAtomic(cfg, "planner:\n  safety_margin_m: 0.2\n");
  expectNamed(explore, cfg, "planner.safety_margin_m");
  // Wrong type three levels down; an enum's allowed names.
  writeFileAtomic(cfg, "simulator:\n  vehicle:\n    mass_kg: heavy\n");
  expectNamed(explore, cfg, "simulator.vehicle.mass_kg");
  writeFileAtomic(cfg, "mapping:\n  integrator:\n    weighting: cubic\n");
  expectNamed(explore, cfg, "mapping.integrator.weighting");
  writeFileAtomic(cfg, "ssc:\n  placement:\n    floor_voxels_below: 1.5\n");
  expectNamed(explore, cfg, "ssc.placement.floor_voxels_below");
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "ep" / "summary.json"));
}

TEST(YamlErrors, AnExperimentErrorNamesTheListElement) {
  test::TempDir tmp;
  const auto exp = tmp.path() / "e.yaml";
  const std::string sweep = "sweep " + exp.string() + " --out " + (tmp.path() / "s").string();
  const std::string head = "approaches: [conventional]\ngain_sets: [conventional]\nseeds: [1]\n";
  writeFileAtomic(exp, head + "scenes: [{preset: house, seed: 1}, {preset: castle}]\n");
  expectNamed(sweep, exp, "scenes[1].preset");
  writeFileAtomic(exp, head + "scenes: [{preset: house, sede: 2}]\n");
  expectNamed(sweep, exp, "scenes[0].sede");
  writeFileAtomic(exp, head + "scenes: [{preset: house}]\nvariants: [{name: a, config: 3}]\n");
  expectNamed(sweep, exp, "variants[0].config");
  writeFileAtomic(exp, "approaches: [conventional]\ngain_sets: [conventional, sideways]\n"
                       "seeds: [1]\nscenes: [{preset: house}]\n");
  expectNamed(sweep, exp, "gain_sets[1]");
}

TEST(YamlErrors, ATrainingConfigErrorNamesTheTrainKey) {
  test::TempDir tmp;
  const auto cfg = tmp.path() / "t.yaml";
  const std::string train = "train --config " + cfg.string() + " --data " +
                            (tmp.path() / "data").string() + " --out " +
                            (tmp.path() / "run").string();
  writeFileAtomic(cfg, "train:\n  epochs: many\n");
  expectNamed(train, cfg, "train.epochs");
  writeFileAtomic(cfg, "train:\n  learning_rat: 0.1\n");
  expectNamed(train, cfg, "train.learning_rat");
}

TEST(YamlErrors, ASceneFileErrorNamesTheRoomOrSection) {
  test::TempDir tmp;
  const auto dir = tmp.path() / "scene";
  ASSERT_EQ(test::runCli("scene generate --preset apartment --seed 2 --out " + dir.string()).code,
            0);
  const auto file = dir / "scene.yaml";
  const std::string good = readFile(file);
  // The first room's type.
  std::string text = good;
  const size_t type = text.find("type: ", text.find("rooms:"));
  ASSERT_NE(type, std::string::npos);
  text.replace(type + 6, text.find('\n', type) - (type + 6), "attic");
  writeFileAtomic(file, text);
  expectNamed("scene info " + dir.string(), file, "rooms[0].type");
  // An unknown key inside a section.
  text = good;
  text.insert(text.find('\n', text.find("bounds:")) + 1, "  mni: [0, 0, 0]\n");
  writeFileAtomic(file, text);
  expectNamed("scene info " + dir.string(), file, "bounds.mni");
}

}  // namespace
}  // namespace foresight
