#include "foresight/inference/ssc_encoder.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "foresight/common/check.h"
#include "foresight/common/parallel.h"
#include "foresight/inference/distance_transform.h"

namespace foresight {

void SscEncoderConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".margin_m", margin_m, 0.01, 1.0);
  requireInRange(prefix + ".min_depth_m", min_depth_m, 0.0, 100.0);
  requireAbove(prefix + ".max_depth_m", max_depth_m, min_depth_m);
  requireInRange(prefix + ".sample_offset", sample_offset, 0.0, 1.0);
  requireInRange(prefix + ".num_threads", num_threads, 1, 256);
}

namespace {

bool validDepth(float d) { return std::isfinite(d) && d > 0.0f; }

}  // namespace

SscInput encodeSscFrame(const DepthImage& depth, const CameraIntrinsics& K,
                        const Transform& T_W_C, const SscVolume& volume,
                        const SscEncoderConfig& config) {
  FORESIGHT_CHECK(depth.width == K.width && depth.height == K.height,
                  "depth image size differs from the intrinsics");
  const int threads = config.num_threads;
  const Mat3d R = T_W_C.linear();
  const Vec3d t = T_W_C.translation();
  const int W = depth.width, H = depth.height;

  SscInput in{volume, W, H, {}, {}, {}, 0, {}};
  in.depth.resize(size_t(W) * size_t(H));
  in.position.assign(size_t(W) * size_t(H), 0);
  std::vector<uint8_t> surface(size_t(kSscFineCount), 0);

  // 1. Surface voxels and the pixel index. Writes of the same 1 from several threads to one
  //    voxel are benign, but are kept race-free by splitting rows and merging afterwards.
  std::vector<std::vector<int64_t>> hits(static_cast<size_t>(threads));
  parallelFor(threads, [&](int k) {
    const auto [v0, v1] = shareOf(H, k, threads);
    for (int64_t v = v0; v < v1; ++v) {
      for (int u = 0; u < W; ++u) {
        const size_t pix = size_t(v) * size_t(W) + size_t(u);
        const float d = depth.data[pix];
        if (!validDepth(d)) {
          in.depth[pix] = 0.0f;
          continue;
        }
        in.depth[pix] = d;
        const Vec3d p_C((double(u) + 0.5 - K.cx) * d / K.fx, (double(v) + 0.5 - K.cy) * d / K.fy,
                        double(d));
        const Vec3d p_W(R(0, 0) * p_C.x() + R(0, 1) * p_C.y() + R(0, 2) * p_C.z() + t.x(),
                        R(1, 0) * p_C.x() + R(1, 1) * p_C.y() + R(1, 2) * p_C.z() + t.y(),
                        R(2, 0) * p_C.x() + R(2, 1) * p_C.y() + R(2, 2) * p_C.z() + t.z());
        Vec3i f;
        if (!volume.fineVoxelOf(p_W, &f)) continue;
        in.position[pix] = SscVolume::finePositionIndex(f[0], f[1], f[2]);
        hits[size_t(k)].push_back(SscVolume::fineTensorIndex(f[0], f[1], f[2]));
      }
    }
  });
  for (const auto& h : hits) {
    for (int64_t i : h) {
      in.surface_voxels += surface[size_t(i)] == 0;
      surface[size_t(i)] = 1;
    }
  }

  // 2. Distance to the nearest surface voxel, truncated at the margin.
  const int region = int(std::lround(config.margin_m / volume.fineVoxelM()));
  const float region_sq = float(region) * float(region);
  std::vector<float> d2 = squaredDistanceTransform(surface, kSscFineDims, region_sq, threads);

  // 3. Sign test and flip, written into the distance buffer. Camera coordinates are
  //    R^T (p − t) summed over world x, y, z in that order, as the reference does, with the
  //    per-axis products precomputed (the same operations, so the same roundings).
  const double unit = volume.fineVoxelM();
  const double off = config.sample_offset;
  const float min_d = float(config.min_depth_m), max_d = float(config.max_depth_m);
  std::array<int, 3> tensor_axis_of_world{};
  for (int n = 0; n < 3; ++n) tensor_axis_of_world[size_t(volume.worldAxis(n))] = n;
  // prod[k][w][i]: R(w, k) · (p_w − t_w) for index i along the tensor axis of world axis w.
  std::array<std::array<std::vector<double>, 3>, 3> prod;
  for (int w = 0; w < 3; ++w) {
    const int n = tensor_axis_of_world[size_t(w)];
    for (int k = 0; k < 3; ++k) prod[size_t(k)][size_t(w)].resize(size_t(kSscFineDims[size_t(n)]));
    for (int i = 0; i < kSscFineDims[size_t(n)]; ++i) {
      Vec3d q = Vec3d::Zero();
      q[n] = (double(i) + off) * unit;
      const double d = volume.toWorld(q)[w] - t[w];
      for (int k = 0; k < 3; ++k) prod[size_t(k)][size_t(w)][size_t(i)] = R(w, k) * d;
    }
  }
  parallelFor(threads, [&](int k) {
    const auto [a0, a1] = shareOf(kSscFineDims[0], k, threads);
    std::array<int, 3> idx{};  // index along the tensor axis of world x, y, z
    for (int64_t a = a0; a < a1; ++a) {
      for (int b = 0; b < kSscFineDims[1]; ++b) {
        for (int c = 0; c < kSscFineDims[2]; ++c) {
          const int64_t vox = SscVolume::fineTensorIndex(int(a), b, c);
          float& out = d2[size_t(vox)];
          if (surface[size_t(vox)]) {
            out = kSscSurface;
            continue;
          }
          const int abc[3] = {int(a), b, c};
          for (int w = 0; w < 3; ++w) idx[size_t(w)] = abc[tensor_axis_of_world[size_t(w)]];
          auto cam = [&](int kk) {
            const auto& pk = prod[size_t(kk)];
            return (pk[0][size_t(idx[0])] + pk[1][size_t(idx[1])]) + pk[2][size_t(idx[2])];
          };
          float flipped = kSscUnseen;
          const double zc = cam(2);
          if (zc > 0.0) {
            const double pu = std::floor(K.fx * (cam(0) / zc) + K.cx);
            const double pv = std::floor(K.fy * (cam(1) / zc) + K.cy);
            if (pu >= 0 && pu < W && pv >= 0 && pv < H) {
              const float dm = depth.data[size_t(pv) * size_t(W) + size_t(pu)];
              if (std::isfinite(dm) && dm >= min_d && dm <= max_d) {
                const double diff = double(dm) - zc;
                const double sign = std::abs(diff) < 1e-4 ? 1.0 : (diff > 0 ? 1.0 : -1.0);
                const double mag =
                    out < region_sq ? std::min(1.0, double(std::sqrt(out)) / region) : 1.0;
                flipped = float(sign * std::max(0.001, 1.0 - mag));
              }
            }
          }
          out = flipped;
        }
      }
    }
  });
  in.tsdf = std::move(d2);
  return in;
}

SscCoarseMasks coarseEvaluationMasks(const std::vector<float>& tsdf) {
  FORESIGHT_CHECK(int64_t(tsdf.size()) == kSscFineCount, "TSDF volume has the wrong size");
  SscCoarseMasks m;
  m.nonempty.assign(size_t(kSscCoarseCount), 0);
  m.occluded.assign(size_t(kSscCoarseCount), 0);
  for (int i = 0; i < kSscCoarseDims[0]; ++i) {
    for (int j = 0; j < kSscCoarseDims[1]; ++j) {
      for (int k = 0; k < kSscCoarseDims[2]; ++k) {
        int nonempty = 0, surface = 0;
        for (int a = 4 * i; a < 4 * i + 4; ++a) {
          for (int b = 4 * j; b < 4 * j + 4; ++b) {
            for (int c = 4 * k; c < 4 * k + 4; ++c) {
              const float f = tsdf[size_t(SscVolume::fineTensorIndex(a, b, c))];
              nonempty += (f <= 0.0f || f == kSscSurface);
              surface += (f == kSscSurface);
            }
          }
        }
        const size_t l = size_t(SscVolume::coarseIndex(i, j, k));
        m.nonempty[l] = nonempty > 0;
        m.occluded[l] = nonempty > 0 && surface <= 2;
      }
    }
  }
  return m;
}

std::vector<uint8_t> coarseViewMask(const SscVolume& volume, const CameraIntrinsics& K,
                                    const Transform& T_W_C, double min_range_m,
                                    double max_range_m) {
  const Transform T_C_W = T_W_C.inverse();
  std::vector<uint8_t> mask(size_t(kSscCoarseCount), 0);
  for (int64_t l = 0; l < kSscCoarseCount; ++l) {
    const Vec3d p_C = T_C_W * volume.coarseCenter_W(SscVolume::coarseFromIndex(l));
    if (p_C.z() < min_range_m || p_C.z() > max_range_m) continue;
    const double u = K.fx * p_C.x() / p_C.z() + K.cx, v = K.fy * p_C.y() / p_C.z() + K.cy;
    mask[size_t(l)] = u >= 0 && u < K.width && v >= 0 && v < K.height;
  }
  return mask;
}

}  // namespace foresight
