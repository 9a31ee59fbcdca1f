#pragma once
/// The real-time network's input (DESIGN.md §9): one depth frame encoded directly on the 60×36×60
/// output grid, one byte per voxel, so encoding costs a few milliseconds instead of PALNet's
/// 240×144×240 TSDF with its distance transform (~100 ms).
///
/// Code of a coarse voxel (tensor order [i][j][k]):
///   0        unseen: its centre projects outside the image, behind the camera, or onto a pixel
///            with no depth in [min_depth_m, max_depth_m];
///   1        surface: at least one valid back-projected depth point falls inside it;
///   2 … 255  seen, not surface: s = clamp((d − z) / truncation_m, −1, 1), with z the centre's
///            planar depth and d the depth of the pixel it projects to, quantised as
///            code = 2 + round((s + 1) / 2 · 253). s > 0 is free space in front of the surface,
///            s < 0 is occluded behind it.
#include <cstdint>
#include <string>
#include <vector>

#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/image.h"
#include "foresight/inference/ssc_volume.h"

namespace foresight {

struct SscGridEncoderConfig {
  double truncation_m = 0.4;
  double min_depth_m = 0.1;
  double max_depth_m = 8.0;
  int num_threads = 2;

  void validate(const std::string& prefix) const;
};

inline constexpr uint8_t kGridUnseen = 0;
inline constexpr uint8_t kGridSurface = 1;
/// Version of the code above; datasets and weights record it, and a mismatch is an error.
inline constexpr int kSscGridEncodingVersion = 1;

/// The code of a seen, non-surface voxel with normalised signed distance `s` ∈ [−1, 1].
inline uint8_t gridCodeOfDistance(double s) {
  const double c = (s < -1.0 ? -1.0 : s > 1.0 ? 1.0 : s);
  return uint8_t(2 + int((c + 1.0) * 0.5 * 253.0 + 0.5));
}
/// Inverse of gridCodeOfDistance for codes ≥ 2.
inline double gridDistanceOfCode(uint8_t code) { return (code - 2) / 253.0 * 2.0 - 1.0; }

/// Encodes `depth` seen from `T_W_C` on the coarse grid of `volume` (kSscCoarseCount bytes).
std::vector<uint8_t> encodeSscGrid(const DepthImage& depth, const CameraIntrinsics& K,
                                   const Transform& T_W_C, const SscVolume& volume,
                                   const SscGridEncoderConfig& config);

}  // namespace foresight
