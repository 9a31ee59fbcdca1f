// foresight render: the scene's camera frame at the start pose and a top-down snapshot.
#include <cstdio>

#include "commands.h"
#include "common_options.h"
#include "foresight/common/atomic_file.h"
#include "foresight/io/image_io.h"
#include "foresight/io/scene_io.h"
#include "foresight/io/scene_report.h"
#include "foresight/render/scene_snapshot.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight::cli {

void registerRenderCommand(CLI::App& app, Action* run) {
  auto* cmd = app.add_subcommand(
      "render", "render the RGB-D frame at the scene's start and a top-down snapshot");
  auto opts = std::make_shared<ConfigOptions>();
  auto out = std::make_shared<std::string>();
  addConfigOptions(cmd, opts.get());
  cmd->add_option("--out", *out, "output folder")->required();
  cmd->callback([=] {
    *run = [=] {
      const ForesightConfig c = resolveConfig(*opts);
      const Scene scene = resolveScene(c.scene);
      const GroundTruth gt = computeGroundTruth(scene, c.ground_truth);
      const RgbdCamera camera(scene, c.camera);
      const Transform T_W_C = scene.T_W_start * c.camera.T_B_C;
      const RgbdFrame frame = camera.render(T_W_C, c.seed, 0);
      OffscreenRenderer renderer;
      RenderView view;
      view.intrinsics = c.camera.intrinsics;
      view.T_W_C = T_W_C;
      const RenderedImage gl_view = renderer.render(sceneMeshes(scene, false, false), view);
      const RenderedImage top = renderSceneTopDown(renderer, scene, c.snapshot.top_down_width_px);
      int valid = 0;
      for (float d : frame.depth.data) valid += d > 0;

      const std::filesystem::path dir(*out);
      ensureDirectory(dir);
      writeFileAtomic(dir / "config.yaml", configToYaml(c));
      writeFileAtomic(dir / "scene_stats.json", sceneStatsJson(scene, gt));
      writePng(dir / "frame_color.png", frame.color);
      writePng(dir / "frame_depth.png", colorizeDepth(frame.depth, c.camera.max_depth_m));
      writeDepthPng16(dir / "frame_depth_mm.png", frame.depth);
      writePng(dir / "frame_labels.png", colorizeLabels(frame.labels));
      writePng(dir / "snapshot_camera.png", gl_view.color);
      writePng(dir / "snapshot_top_down.png", top.color);
      std::printf("scene '%s' (%zu objects, %zu triangles); frame at start: %d of %d pixels valid\n",
                  scene.name.c_str(), scene.objects.size(), scene.triangleCount(), valid,
                  int(frame.depth.size()));
      std::printf("wrote %s/{config.yaml,scene_stats.json,frame_color.png,frame_depth.png,"
                  "frame_depth_mm.png,frame_labels.png,snapshot_camera.png,snapshot_top_down.png}\n",
                  dir.string().c_str());
    };
  });
}

}  // namespace foresight::cli
