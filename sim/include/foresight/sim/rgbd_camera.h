#pragma once
/// Embree 3 RGB-D camera: depth, colour, semantic class and object id from one ray cast per
/// pixel (DESIGN.md §4).
#include <cstdint>
#include <memory>
#include <string>

#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/image.h"
#include "foresight/scenes/scene.h"
#include "foresight/sim/depth_noise.h"

namespace foresight {

/// Camera mount of the thesis (Table 4.1): 0.3 m ahead of the body origin, looking along body x.
Transform defaultCameraMount();

struct RgbdCameraConfig {
  CameraIntrinsics intrinsics = CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2);
  Transform T_B_C = defaultCameraMount();  ///< optical camera frame in the body frame
  double rate_hz = 10.0;
  /// Returns beyond this planar depth are invalid (0). Mapping uses its own, shorter range.
  double max_depth_m = 10.0;
  DepthNoiseConfig noise;
  int num_threads = 2;

  void validate(const std::string& prefix) const;
};

enum class TraceMode {
  kPacket16,  ///< coherent 4x4 pixel packets (rtcIntersect16)
  kPacket8,   ///< coherent 4x2 pixel packets (rtcIntersect8)
  kPacket4,   ///< coherent 2x2 pixel packets (rtcIntersect4)
  kAuto,      ///< the packet width the CPU runs natively (Embree's device properties)
  kSingle,    ///< one rtcIntersect1 per pixel (reference for the benchmark)
};

/// What a render writes: every image, or depth and colour only (the labels and object ids are
/// then left empty, 0 x 0): what an episode's loop reads (the TSDF integrates depth and colour).
enum class RgbdChannels { kAll, kDepthColor };

class RgbdCamera {
 public:
  /// Builds the Embree BVH of `scene` (one geometry per object, geometry id = object index). The
  /// scene is copied into Embree's buffers; it need not outlive the camera.
  RgbdCamera(const Scene& scene, const RgbdCameraConfig& config);
  ~RgbdCamera();
  RgbdCamera(const RgbdCamera&) = delete;
  RgbdCamera& operator=(const RgbdCamera&) = delete;

  /// Renders the view of optical frame `T_W_C`. `frame_index` and `noise_seed` feed the noise
  /// model; the result is independent of the thread count and of `mode`, except for ~1 ulp
  /// differences between Embree's packet and single-ray kernels.
  RgbdFrame render(const Transform& T_W_C, uint64_t noise_seed, uint64_t frame_index,
                   TraceMode mode = TraceMode::kAuto) const;
  /// The same into `frame`, reusing its buffers when they have the camera's size (every pixel
  /// is overwritten): what a render loop should call.
  void renderInto(const Transform& T_W_C, uint64_t noise_seed, uint64_t frame_index,
                  RgbdFrame* frame, TraceMode mode = TraceMode::kAuto,
                  RgbdChannels channels = RgbdChannels::kAll) const;

  /// The frame's rays alone, in native packets on the calling thread, nothing written: Embree's
  /// own throughput on this scene and CPU, the ceiling `bench camera` sets beside a full render.
  /// Returns the number of rays that hit within max depth.
  int64_t traceBare(const Transform& T_W_C) const;
  /// What TraceMode::kAuto traces with on this CPU.
  TraceMode nativeMode() const;

  const RgbdCameraConfig& config() const { return config_; }

 private:
  struct Impl;
  RgbdCameraConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foresight
