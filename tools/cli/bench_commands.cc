// foresight bench camera: Embree camera throughput, packets vs single rays, 1 and 2 threads.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "bench_mapping.h"
#include "commands.h"
#include "common_options.h"
#include "foresight/common/random.h"
#include "foresight/io/scene_io.h"
#include "foresight/sim/rgbd_camera.h"
#include "foresight/sim/simulator.h"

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

// Embree alone on the same poses (RgbdCamera::traceBare): the ceiling a render could reach.
Timing timeBare(const Scene& scene, const RgbdCameraConfig& config, const std::vector<Transform>& poses) {
  const RgbdCamera camera(scene, config);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  int64_t hits = 0;
  for (int i = 0; i < 3; ++i) hits += camera.traceBare(poses[size_t(i) % poses.size()]);
  std::vector<double> ms;
  for (const Transform& pose : poses) {
    const auto t0 = std::chrono::steady_clock::now();
    hits += camera.traceBare(pose);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count());
  }
  if (hits == 0) std::printf("(no ray hit the scene: the bare figure is of empty space)\n");
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2];
  const double rays = double(config.intrinsics.width) * config.intrinsics.height;
  return {median, rays / (median * 1e-3) / 1e6};
}

Timing timeRuns(const Scene& scene, RgbdCameraConfig config, int threads, TraceMode mode,
                const std::vector<Transform>& poses, bool noise = false) {
  config.num_threads = threads;
  config.noise.enabled = noise;
  const RgbdCamera camera(scene, config);
  // The BVH build leaves TBB workers spinning for a moment; let them sleep before timing.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  RgbdFrame frame;  // reused, as a render loop does
  for (int i = 0; i < 3; ++i) camera.renderInto(poses[size_t(i) % poses.size()], 0, 0, &frame, mode);
  std::vector<double> ms;
  for (size_t i = 0; i < poses.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    camera.renderInto(poses[i], 0, i, &frame, mode);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2];
  const double rays = double(config.intrinsics.width) * config.intrinsics.height;
  return {median, rays / (median * 1e-3) / 1e6};
}


// Flight alone: physics + controller on a circle through the start room of the scene.
void benchSim(const ForesightConfig& c, double duration_s) {
  const Scene scene = resolveScene(c.scene);
  SimulatorConfig sc = c.simulator;
  sc.collision_policy = CollisionPolicy::kContinue;  // keep flying to time the whole run
  const Vec3d centre = scene.T_W_start.translation();
  Transform T0 = Transform::Identity();
  const double r = 0.4;
  T0.translation() = centre + Vec3d(r, 0, 0);
  Simulator sim(scene, sc, T0);
  const double w = 1.0;
  sim.setReference([&](double t) {
    TrajectoryPoint p;
    const double th = w * t;
    const Vec3d n(std::cos(th), std::sin(th), 0), tg(-std::sin(th), std::cos(th), 0);
    p.position_W = centre + r * n;
    p.velocity_W = r * w * tg;
    p.acceleration_W = -r * w * w * n;
    p.jerk_W = -r * w * w * w * tg;
    p.yaw_rad = th;
    p.yaw_rate_rad_s = w;
    return p;
  });
  const auto t0 = std::chrono::steady_clock::now();
  int64_t steps = 0;
  while (sim.time() < duration_s && !sim.stopped()) {
    sim.step();
    ++steps;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("scene '%s': %zu static triangles; %.0f s simulated at %.1f ms steps\n",
              scene.name.c_str(), scene.triangleCount(), sim.time(), 1e3 * sc.physics_dt_s);
  std::printf("physics + controller: %.0f steps/s (%.2f us/step), real-time factor %.0fx\n",
              steps / wall, 1e6 * wall / steps, sim.time() / wall);
  std::printf("collisions during the run: %zu, numerical warnings: %d\n", sim.collisions().size(),
              sim.numericalWarnings());
}

}  // namespace

void registerBenchCommands(CLI::App& app, Action* run) {
  CLI::App* bench = app.add_subcommand("bench", "measure speed against references in one run");
  bench->require_subcommand(1);
  {
    auto* map_cmd = bench->add_subcommand(
        "mapping", "TSDF integration vs Open3D and OctoMap on the same frames, with map quality");
    auto opts = std::make_shared<ConfigOptions>();
    auto frames = std::make_shared<int>(300);
    auto stride = std::make_shared<int>(10);
    addConfigOptions(map_cmd, opts.get());
    map_cmd->add_option("--frames", *frames, "frames along the loop")->check(CLI::Range(2, 100000));
    map_cmd->add_option("--reference-stride", *stride, "raycast reference on every N-th frame")
        ->check(CLI::Range(1, 100000));
    map_cmd->callback([=] { *run = [=] { benchMapping(resolveConfig(*opts), *frames, *stride); }; });
  }
  {
    auto* sim_cmd = bench->add_subcommand("sim", "quadrotor physics + controller speed");
    auto opts = std::make_shared<ConfigOptions>();
    auto duration = std::make_shared<double>(120.0);
    addConfigOptions(sim_cmd, opts.get());
    sim_cmd->add_option("--duration", *duration, "simulated seconds")->check(CLI::Range(1.0, 1e5));
    sim_cmd->callback([=] { *run = [=] { benchSim(resolveConfig(*opts), *duration); }; });
  }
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
      std::printf("scene '%s': %zu triangles; %dx%d, noise off unless noted, %d frames per row "
                  "(median)\n",
                  scene.name.c_str(), scene.triangleCount(), c.camera.intrinsics.width,
                  c.camera.intrinsics.height, *frames);
      const TraceMode native = RgbdCamera(scene, c.camera).nativeMode();
      std::printf("packets: the CPU's native width, %s rays (what episodes use)\n",
                  native == TraceMode::kPacket16 ? "16" : native == TraceMode::kPacket8 ? "8" : "4");
      std::printf("%-12s %8s %12s %10s %10s\n", "mode", "threads", "ms/frame", "frames/s",
                  "Mrays/s");
      const Timing bare = timeBare(scene, c.camera, poses);
      const Timing q16 = timeRuns(scene, c.camera, 1, TraceMode::kPacket16, poses);
      const Timing q8 = timeRuns(scene, c.camera, 1, TraceMode::kPacket8, poses);
      const Timing q4 = timeRuns(scene, c.camera, 1, TraceMode::kPacket4, poses);
      const Timing p1 = timeRuns(scene, c.camera, 1, TraceMode::kAuto, poses);
      const Timing p2 = timeRuns(scene, c.camera, 2, TraceMode::kAuto, poses);
      const Timing s1 = timeRuns(scene, c.camera, 1, TraceMode::kSingle, poses);
      const Timing s2 = timeRuns(scene, c.camera, 2, TraceMode::kSingle, poses);
      const Timing n1 = timeRuns(scene, c.camera, 1, TraceMode::kAuto, poses, true);
      const Timing n2 = timeRuns(scene, c.camera, 2, TraceMode::kAuto, poses, true);
      auto row = [](const char* mode, int threads, const Timing& t) {
        std::printf("%-12s %8d %12.2f %10.1f %10.1f\n", mode, threads, t.ms_per_frame,
                    1000.0 / t.ms_per_frame, t.mrays_per_s);
      };
      row("embree only", 1, bare);
      row("packets", 1, p1);
      row("packets", 2, p2);
      row("packet16", 1, q16);
      row("packet8", 1, q8);
      row("packet4", 1, q4);
      row("single", 1, s1);
      row("single", 2, s2);
      row("+noise", 1, n1);
      row("+noise", 2, n2);
      std::printf("packet speed-up over single rays: %.2fx (1 thread), %.2fx (2 threads)\n",
                  s1.ms_per_frame / p1.ms_per_frame, s2.ms_per_frame / p2.ms_per_frame);
      std::printf("2-thread scaling of packets: %.2fx; packets per core: %.1f Mrays/s "
                  "(target >= 60)\n",
                  p1.ms_per_frame / p2.ms_per_frame, p1.mrays_per_s);
      std::printf("depth-noise model (packets): +%.2f ms/frame on 1 thread, +%.2f on 2\n",
                  n1.ms_per_frame - p1.ms_per_frame, n2.ms_per_frame - p2.ms_per_frame);
      std::printf("Embree alone (8-ray packets, nothing written): %.1f Mrays/s on 1 thread; the "
                  "camera's own set-up, shading and writes add %.2f ms/frame (%.0f %% of a frame)\n",
                  bare.mrays_per_s, p1.ms_per_frame - bare.ms_per_frame,
                  100 * (p1.ms_per_frame - bare.ms_per_frame) / p1.ms_per_frame);
    };
  });
}

}  // namespace foresight::cli
