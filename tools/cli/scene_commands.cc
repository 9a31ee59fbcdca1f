// foresight scene generate | info | import
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "commands.h"
#include "common_options.h"
#include "foresight/common/atomic_file.h"
#include "foresight/io/image_io.h"
#include "foresight/io/scene_io.h"
#include "foresight/io/scene_report.h"
#include "foresight/render/scene_snapshot.h"

namespace foresight::cli {

void addConfigOptions(CLI::App* cmd, ConfigOptions* o) {
  cmd->add_option("--config", o->config_file, "YAML config (default: built-in defaults)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--preset", o->preset, "house preset: apartment, house, office, large_flat");
  cmd->add_option("--scene-seed", o->scene_seed, "seed of the generated scene")
      ->check(kNonNegativeInteger);
  cmd->add_option("--size-scale", o->size_scale, "footprint scale of the generated scene");
  cmd->add_option("--scene", o->scene_file, "scene.yaml (or its folder) instead of generating");
}

void addViewpointOptions(CLI::App* cmd, ViewpointSamplerConfig* v) {
  cmd->add_option("--min-height", v->min_height_m, "lowest body height of a viewpoint (m)")
      ->capture_default_str();
  cmd->add_option("--max-height", v->max_height_m, "highest body height of a viewpoint (m)")
      ->capture_default_str();
  cmd->add_option("--clearance", v->clearance_m, "free distance around a viewpoint's body (m)")
      ->capture_default_str();
  cmd->add_option("--tilt-sigma", v->tilt_sigma_deg,
                  "standard deviation of body roll and pitch (deg, clipped at 3 sigma)")
      ->capture_default_str();
  cmd->add_option("--doorway-fraction", v->doorway_fraction,
                  "share of viewpoints drawn in and beside doorways")
      ->capture_default_str();
  cmd->add_option("--doorway-reach", v->doorway_reach_m,
                  "how far across the wall (m; half of it along) a doorway viewpoint may be")
      ->capture_default_str();
}

void printLine(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

ForesightConfig resolveConfig(const ConfigOptions& o) {
  ForesightConfig c = o.config_file.empty() ? ForesightConfig{} : loadConfig(o.config_file);
  if (o.preset) {
    const auto p = parseHousePreset(*o.preset);
    if (!p) {
      throw std::invalid_argument("--preset: got '" + *o.preset +
                                  "', allowed: " + enumNameList(kHousePresetNames));
    }
    c.scene.generator.preset = *p;
  }
  if (o.scene_seed) c.scene.seed = *o.scene_seed;
  if (o.size_scale) c.scene.generator.size_scale = *o.size_scale;
  if (o.scene_file) c.scene.file = *o.scene_file;
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("command line: ") + e.what());
  }
  return c;
}

namespace {

// Everything is computed before the first byte is written; each file is written atomically.
void writeSceneFolder(const Scene& scene, const ForesightConfig& config,
                      const std::filesystem::path& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const GroundTruth gt = computeGroundTruth(scene, config.ground_truth);
  const double gt_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  OffscreenRenderer renderer;
  const RenderedImage top = renderSceneTopDown(renderer, scene, config.snapshot.top_down_width_px);
  const std::string stats = sceneStatsJson(scene, gt);
  saveScene(scene, out);
  writeFileAtomic(out / "ground_truth.json", stats);
  writePng(out / "top_down.png", top.color);
  std::printf("scene '%s': %zu objects, %zu triangles, %zu rooms, %zu doors\n", scene.name.c_str(),
              scene.objects.size(), scene.triangleCount(), scene.rooms.size(), scene.doors.size());
  std::printf("ground truth (%.2f m voxels, %.2f s): %lld explorable free + %lld occupied voxels "
              "(%.1f m^3)\n",
              gt.occupancy.voxel_size_m, gt_s, (long long)gt.counts.explorable_free,
              (long long)gt.counts.explorable_occupied,
              double(gt.counts.explorable()) * gt.voxelVolumeM3());
  std::printf("wrote %s/{scene.yaml,scene.obj,labels.json,scene.ply,ground_truth.json,"
              "top_down.png}\n",
              out.string().c_str());
}

}  // namespace

void registerSceneCommands(CLI::App& app, Action* run) {
  CLI::App* scene = app.add_subcommand("scene", "generate, inspect and import scenes");
  scene->require_subcommand(1);

  {
    auto* cmd = scene->add_subcommand("generate", "generate a house with its ground truth");
    auto opts = std::make_shared<ConfigOptions>();
    auto out = std::make_shared<std::string>();
    addConfigOptions(cmd, opts.get());
    cmd->add_option("--seed", opts->scene_seed, "seed of the generated scene (= --scene-seed)")
        ->check(kNonNegativeInteger);
    cmd->add_option("--out", *out, "output folder")->required();
    cmd->callback([=] {
      *run = [=] {
        const ForesightConfig c = resolveConfig(*opts);
        if (!c.scene.file.empty()) throw std::invalid_argument("--scene: generate makes a new scene");
        writeSceneFolder(resolveScene(c.scene), c, *out);
      };
    });
  }
  {
    auto* cmd = scene->add_subcommand("info", "print statistics of a scene and its ground truth");
    auto file = std::make_shared<std::string>();
    auto voxel = std::make_shared<double>(kDefaultVoxelSizeM);
    cmd->add_option("FILE", *file, "scene.yaml or its folder")->required();
    cmd->add_option("--voxel-size", *voxel, "ground-truth voxel size (m)");
    cmd->callback([=] {
      *run = [=] {
        GroundTruthConfig g;
        g.voxel_size_m = *voxel;
        g.validate("--voxel-size");
        const Scene s = loadScene(*file);
        std::fputs(sceneStatsJson(s, computeGroundTruth(s, g)).c_str(), stdout);
      };
    });
  }
  {
    auto* cmd = scene->add_subcommand("import", "import an OBJ/PLY mesh with a label side-car");
    auto mesh = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto opts = std::make_shared<MeshImportOptions>();
    auto start = std::make_shared<std::vector<double>>();
    auto yaw_deg = std::make_shared<double>(0.0);
    auto labels = std::make_shared<std::string>();
    cmd->add_option("MESH", *mesh, "mesh file (.obj with named objects, or .ply)")->required();
    cmd->add_option("--labels", *labels, "JSON side-car: {\"objects\": {name: class}}")
        ->required();
    cmd->add_option("--start", *start, "start position x y z (m)")->expected(3);
    cmd->add_option("--yaw-deg", *yaw_deg, "start heading (degrees)");
    cmd->add_option("--name", opts->name, "scene name (default: mesh file stem)");
    cmd->add_option("--out", *out, "output scene folder")->required();
    cmd->callback([=] {
      *run = [=] {
        MeshImportOptions o = *opts;
        o.labels = *labels;
        if (!start->empty()) o.start_position_m = Vec3d((*start)[0], (*start)[1], (*start)[2]);
        o.start_yaw_rad = *yaw_deg * M_PI / 180.0;
        const Scene s = importMesh(*mesh, o);
        writeSceneFolder(s, ForesightConfig{}, *out);
      };
    });
  }
}

}  // namespace foresight::cli
