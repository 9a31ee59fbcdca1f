#include "foresight/inference/ssc_grid_encoder.h"

#include <cmath>

#include "foresight/common/check.h"
#include "foresight/common/parallel.h"

namespace foresight {

void SscGridEncoderConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".truncation_m", truncation_m, 0.01, 10.0);
  requireInRange(prefix + ".min_depth_m", min_depth_m, 0.0, 100.0);
  requireAbove(prefix + ".max_depth_m", max_depth_m, min_depth_m);
  requireInRange(prefix + ".num_threads", num_threads, 1, 256);
}

std::vector<uint8_t> encodeSscGrid(const DepthImage& depth, const CameraIntrinsics& K,
                                   const Transform& T_W_C, const SscVolume& volume,
                                   const SscGridEncoderConfig& config) {
  FORESIGHT_CHECK(depth.width == K.width && depth.height == K.height,
                  "depth image size differs from the intrinsics");
  const int threads = config.num_threads;
  const int W = depth.width, H = depth.height;
  const Transform T_C_W = T_W_C.inverse();
  const double inv_cv = 1.0 / volume.coarseVoxelM();
  const double inv_fx = 1.0 / K.fx, inv_fy = 1.0 / K.fy;
  std::vector<uint8_t> code(size_t(kSscCoarseCount), kGridUnseen);

  // 1. Seen voxels: project each centre into the image (each worker owns a slab of i).
  parallelFor(threads, [&](int w) {
    const auto [i0, i1] = shareOf(kSscCoarseDims[0], w, threads);
    for (int64_t i = i0; i < i1; ++i) {
      for (int j = 0; j < kSscCoarseDims[1]; ++j) {
        for (int k = 0; k < kSscCoarseDims[2]; ++k) {
          const Vec3d p_C = T_C_W * volume.coarseCenter_W(Vec3i(int(i), j, k));
          const double z = p_C.z();
          if (z <= 0.0) continue;
          const double inv_z = 1.0 / z;
          const double u = K.fx * p_C.x() * inv_z + K.cx;
          const double v = K.fy * p_C.y() * inv_z + K.cy;
          if (!(u >= 0.0 && v >= 0.0 && u < W && v < H)) continue;
          const float d = depth.data[size_t(int(v)) * size_t(W) + size_t(int(u))];
          if (!std::isfinite(d) || d < config.min_depth_m || d > config.max_depth_m) continue;
          code[size_t(SscVolume::coarseIndex(int(i), j, k))] =
              gridCodeOfDistance((double(d) - z) / config.truncation_m);
        }
      }
    }
  });

  // 2. Surface voxels from the back-projected points. Several workers may write the same 1 to
  //    a voxel; each worker collects its hits and they are merged afterwards (race-free).
  const Mat3d R = T_W_C.linear();
  const Vec3d t = T_W_C.translation();
  std::vector<std::vector<int64_t>> hits(static_cast<size_t>(threads));
  parallelFor(threads, [&](int w) {
    const auto [v0, v1] = shareOf(H, w, threads);
    for (int64_t v = v0; v < v1; ++v) {
      for (int u = 0; u < W; ++u) {
        const float d = depth.data[size_t(v) * size_t(W) + size_t(u)];
        if (!std::isfinite(d) || d < config.min_depth_m || d > config.max_depth_m) continue;
        // Divisions replaced by reciprocals: they dominated this loop.
        const Vec3d p_C((double(u) + 0.5 - K.cx) * d * inv_fx,
                        (double(v) + 0.5 - K.cy) * d * inv_fy, double(d));
        const Vec3d q = volume.toVolume(R * p_C + t) * inv_cv;
        // Non-negative first, so truncation is floor (std::floor is a slow call without SSE4.1).
        if (!(q.x() >= 0.0 && q.y() >= 0.0 && q.z() >= 0.0)) continue;
        const Vec3i c(int(q.x()), int(q.y()), int(q.z()));
        if (c.x() >= kSscCoarseDims[0] || c.y() >= kSscCoarseDims[1] || c.z() >= kSscCoarseDims[2]) {
          continue;
        }
        hits[size_t(w)].push_back(SscVolume::coarseIndex(c.x(), c.y(), c.z()));
      }
    }
  });
  for (const auto& list : hits) {
    for (int64_t l : list) code[size_t(l)] = kGridSurface;
  }
  return code;
}

}  // namespace foresight
