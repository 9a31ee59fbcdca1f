// foresight bench camera: Embree camera throughput, packets vs single rays, 1 and 2 threads.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "commands.h"
#include "common_options.h"
#include "foresight/common/random.h"
#include "foresight/pipeline/scene_io.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight::cli {
namespace {

// Camera poses inside the rooms of a generated scene, at MAV heights, seeded.
std::vector<Transform> benchPoses(const Scene& scene, const Transform& T_B_C, int n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Transform> poses;
  for (int i = 0; i < n; ++i) {
    Aabb box = scene.bounds;
    if (!scene.rooms.empty()) box = scene.rooms[size_t(i) % scene.rooms.size()].interior;
    Transform T_W_B = Transform::Identity();
    T_W_B.translation() = Vec3d(rng.uniform(box.min.x() + 0.3, box.max.x() - 0.3),
                                rng.uniform(box.min.y() + 0.3, box.max.y() - 0.3),
                                rng.uniform(0.8, 1.8));
    T_W_B.linear() = Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3d::UnitZ()).toRotationMatrix();
    poses.push_back(T_W_B * T_B_C);
  }
  return poses;
}

struct Timing {
  double ms_per_frame;
  double mrays_per_s;
};

Timing timeRuns(const Scene& scene, RgbdCameraConfig config, int threads, TraceMode mode,
                const std::vector<Transform>& poses) {
  config.num_threads = threads;
  config.noise.enabled = false;
  const RgbdCamera camera(scene, config);
  for (int i = 0; i < 3; ++i) camera.render(poses[size_t(i) % poses.size()], 0, 0, mode);  // warm-up
  std::vector<double> ms;
  for (size_t i = 0; i < poses.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    camera.render(poses[i], 0, i, mode);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2];
  const double rays = double(config.intrinsics.width) * config.intrinsics.height;
  return {median, rays / (median * 1e-3) / 1e6};
}

}  // namespace

void registerBenchCommands(CLI::App& app, Action* run) {
  CLI::App* bench = app.add_subcommand("bench", "measure speed against references in one run");
  bench->require_subcommand(1);
  auto* cmd = bench->add_subcommand("camera", "Embree RGB-D camera throughput");
  auto opts = std::make_shared<ConfigOptions>();
  auto frames = std::make_shared<int>(60);
  addConfigOptions(cmd, opts.get());
  cmd->add_option("--frames", *frames, "frames per configuration")->check(CLI::Range(5, 10000));
  cmd->callback([=] {
    *run = [=] {
      const ForesightConfig c = resolveConfig(*opts);
      const Scene scene = resolveScene(c.scene);
      const auto poses = benchPoses(scene, c.camera.T_B_C, *frames, c.seed);
      std::printf("scene '%s': %zu triangles; %dx%d, %d frames per row (median)\n",
                  scene.name.c_str(), scene.triangleCount(), c.camera.intrinsics.width,
                  c.camera.intrinsics.height, *frames);
      std::printf("%-10s %8s %12s %10s %10s\n", "mode", "threads", "ms/frame", "frames/s",
                  "Mrays/s");
      const Timing p1 = timeRuns(scene, c.camera, 1, TraceMode::kPacket16, poses);
      const Timing p2 = timeRuns(scene, c.camera, 2, TraceMode::kPacket16, poses);
      const Timing s1 = timeRuns(scene, c.camera, 1, TraceMode::kSingle, poses);
      const Timing s2 = timeRuns(scene, c.camera, 2, TraceMode::kSingle, poses);
      auto row = [](const char* mode, int threads, const Timing& t) {
        std::printf("%-10s %8d %12.2f %10.1f %10.1f\n", mode, threads, t.ms_per_frame,
                    1000.0 / t.ms_per_frame, t.mrays_per_s);
      };
      row("packet16", 1, p1);
      row("packet16", 2, p2);
      row("single", 1, s1);
      row("single", 2, s2);
      std::printf("packet speed-up over single rays: %.2fx (1 thread), %.2fx (2 threads)\n",
                  s1.ms_per_frame / p1.ms_per_frame, s2.ms_per_frame / p2.ms_per_frame);
      std::printf("2-thread scaling of packets: %.2fx; packets per core: %.1f Mrays/s "
                  "(target >= 60)\n",
                  p1.ms_per_frame / p2.ms_per_frame, p1.mrays_per_s);
    };
  });
}

}  // namespace foresight::cli
