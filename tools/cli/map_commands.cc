// foresight map build | info: the measured map along a fixed camera loop, and map files.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common_options.h"
#include "foresight/mapping/map_views.h"
#include "foresight/mapping/map_metrics.h"
#include "foresight/mapping/map_serialization.h"
#include "foresight/mapping/mesh_extraction.h"
#include "foresight/common/atomic_file.h"
#include "foresight/studies/camera_paths.h"
#include "foresight/io/map_io.h"
#include "foresight/io/scene_io.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight::cli {
namespace {

nlohmann::ordered_json metricsJson(const MapMetrics& m) {
  auto num = [](double v) { return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v); };
  return {{"explorable_voxels", m.explorable},
          {"tp_free", m.tp_free},
          {"fp_free", m.fp_free},
          {"tp_occupied", m.tp_occupied},
          {"fp_occupied", m.fp_occupied},
          {"unknown", m.unknown},
          {"precision_free", num(m.precision_free)},
          {"recall_occupied", num(m.recall_occupied)},
          {"recall_occupied_all", num(m.recall_occupied_all)},
          {"coverage", num(m.coverage)},
          {"observed_fraction", num(m.observed_fraction)},
          {"iou_occupied", num(m.iou_occupied)}};
}

}  // namespace

void registerMapCommands(CLI::App& app, Action* run) {
  CLI::App* map = app.add_subcommand("map", "build, write and inspect measured maps");
  map->require_subcommand(1);
  {
    auto* cmd = map->add_subcommand(
        "build", "integrate frames along a loop in the first room; write map, surface, metrics");
    auto opts = std::make_shared<ConfigOptions>();
    auto frames = std::make_shared<int>(100);
    auto out = std::make_shared<std::string>();
    addConfigOptions(cmd, opts.get());
    cmd->add_option("--frames", *frames, "frames along the loop")->check(CLI::Range(1, 100000));
    cmd->add_option("--out", *out, "output folder")->required();
    cmd->callback([=] {
      *run = [=] {
        const ForesightConfig c = resolveConfig(*opts);
        const Scene scene = resolveScene(c.scene);
        if (scene.rooms.empty()) {
          // The loop circles the first room; without one it circled the bounds and usually saw
          // nothing (an empty map and NaN metrics, exit 0).
          throw std::invalid_argument(
              (c.scene.file.empty() ? "scene '" + scene.name + "'" : c.scene.file) +
              ": has no rooms, and map build loops the camera through the first room (an "
              "imported mesh has none: use explore, which flies from the start pose)");
        }
        const GroundTruth gt = computeGroundTruth(scene, c.ground_truth);
        const RgbdCamera camera(scene, c.camera);
        TsdfMap tsdf(c.mapping.mapConfig(c.ground_truth.voxel_size_m));
        const ProjectiveTsdfIntegrator integrator(c.mapping.integrator, c.camera.intrinsics);
        const auto poses = roomLoopPoses(scene, c.camera.T_B_C, *frames);
        RgbdFrame frame;
        for (size_t i = 0; i < poses.size(); ++i) {
          camera.renderInto(poses[i], c.seed, i, &frame);
          integrator.integrate(frame, &tsdf);
        }
        if (tsdf.observedVoxelCount() == 0) {
          throw std::invalid_argument("map build: the " + std::to_string(*frames) +
                                      " frames observed no voxel (the first room's loop sees "
                                      "nothing within camera.max_depth_m); nothing written");
        }
        // Scored with the ground truth's occupied rule (the planner's is one voxel thick).
        const MapMetrics m = computeMapMetrics(
            MapView(MapViewKind::kMeasured, &tsdf, nullptr, 0.95, MeasuredRule::kScoring), gt);
        const ColoredTriangleMesh mesh = extractSurfaceMesh(tsdf);
        const std::filesystem::path dir(*out);
        ensureDirectory(dir);
        writeFileAtomic(dir / "config.yaml", configToYaml(c));
        writeTsdfMapFile(dir / "measured_map.fsmap", tsdf);
        writeColoredMeshPly(dir / "measured_surface.ply", mesh);
        writeFileAtomic(dir / "map_metrics.json", metricsJson(m).dump(2) + "\n");
        std::printf("%d frames: %zu blocks, %zu observed voxels, surface %zu triangles\n", *frames,
                    tsdf.layer().numBlocks(), tsdf.observedVoxelCount(), mesh.triangles.size());
        std::printf("free precision %.4f, occupied recall %.4f (observed) %.4f (all), coverage "
                    "%.4f\n",
                    m.precision_free, m.recall_occupied, m.recall_occupied_all, m.coverage);
        std::printf("wrote %s/{config.yaml,measured_map.fsmap,measured_surface.ply,"
                    "map_metrics.json}\n",
                    dir.string().c_str());
      };
    });
  }
  {
    auto* cmd = map->add_subcommand("info", "check a map file and print what it holds");
    auto file = std::make_shared<std::string>();
    cmd->add_option("FILE", *file, "a .fsmap file")->required();
    cmd->callback([=] {
      *run = [=] {
        const TsdfMap m = readTsdfMapFile(*file);  // checks the file, names it in errors
        uint32_t version = 0;  // read, so the header was there: magic (8 bytes), then version
        std::ifstream in(*file, std::ios::binary);
        in.seekg(8);
        in.read(reinterpret_cast<char*>(&version), sizeof(version));
        size_t hit = 0;
        m.layer().forEachBlock([&](const Block<TsdfVoxel>& b) {
          for (const TsdfVoxel& v : b.voxels) hit += v.hits > 0;
        });
        std::printf("%s: format version %u, voxel %.3f m, truncation %.3f m, %zu blocks, "
                    "%zu observed voxels, %zu holding surface points (checksum ok)\n",
                    file->c_str(), version, m.config().voxel_size_m, m.config().truncation_m,
                    m.layer().numBlocks(), m.observedVoxelCount(), hit);
      };
    });
  }
}

}  // namespace foresight::cli
