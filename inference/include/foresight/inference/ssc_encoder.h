#pragma once
/// SSC input encoding (DESIGN.md §9, shared/models/ENCODING.md): one depth frame and its pose →
/// the flipped TSDF on the 240×144×240 volume and the pixel→voxel index of PALNet's 2D branch.
#include <cstdint>
#include <string>
#include <vector>

#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/image.h"
#include "foresight/inference/ssc_volume.h"

namespace foresight {

struct SscEncoderConfig {
  /// Truncation of the distance to the nearest surface voxel. 0.24 m (12 fine voxels) is the
  /// margin of the NYU training data; the thesis ran inference with 0.04 m.
  double margin_m = 0.24;
  /// Depth the sign test accepts (the reference's [0.5, 8] m); outside it a voxel is unseen.
  double min_depth_m = 0.5;
  double max_depth_m = 8.0;
  /// Where the sign test samples a fine voxel, in voxels from its minimum-coordinate corner
  /// along every volume axis: 0 = the corner (the reference code), 0.5 = the centre.
  double sample_offset = 0.5;
  int num_threads = 2;

  void validate(const std::string& prefix) const;
};

/// Flipped TSDF values (ENCODING.md): surface 1, observed free (0.001, 1), unseen and far free
/// +0.001, occluded in view (−1, −0.001].
inline constexpr float kSscSurface = 1.0f;
inline constexpr float kSscUnseen = 0.001f;

struct SscInput {
  SscVolume volume;
  int width = 0;
  int height = 0;
  /// Depth in metres, row-major; invalid pixels (0, NaN, negative) are 0.
  std::vector<float> depth;
  /// Flipped TSDF in tensor order [a][b][c].
  std::vector<float> tsdf;
  /// Per pixel v·width + u: SscVolume::finePositionIndex of the voxel its back-projected point
  /// falls in; 0 where it falls in none or has no depth (the reference convention, so such
  /// pixels share voxel 0 in the max-pooling).
  std::vector<int64_t> position;
  int64_t surface_voxels = 0;
  /// encodeSscGrid's code on the coarse grid (ssc_grid_encoder.h); empty for PALNet's input.
  std::vector<uint8_t> grid;
};

/// Encodes a depth frame seen from `T_W_C` (optical camera to world) into `volume`:
///  1. every pixel with finite depth > 0 is back-projected through `K` (pixel centres
///     (u + 0.5, v + 0.5), CameraIntrinsics' convention) and marks the fine voxel it falls in as
///     surface, recording its index;
///  2. every other voxel's sample point is projected into the image; behind the camera, outside
///     it, or where the pixel's depth is outside [min_depth_m, max_depth_m] it is unseen (+1
///     before the flip), else it gets sign(d_measured − z) (+1 on ties within 0.1 mm) and the
///     magnitude min(1, r / margin), r the exact Euclidean distance to the nearest surface voxel
///     (separable distance transform);
///  3. flip: f = sign(v)·max(0.001, 1 − |v|), surface → 1.
SscInput encodeSscFrame(const DepthImage& depth, const CameraIntrinsics& K,
                        const Transform& T_W_C, const SscVolume& volume,
                        const SscEncoderConfig& config);

/// Coarse (60×36×60, tensor order) masks derived from a flipped TSDF, as the reference
/// evaluation defines them: `nonempty` marks 4³ blocks holding an occluded (f < 0) or surface
/// (f = 1) voxel (the thesis's evaluated voxels); `occluded` those of them with at most two
/// surface voxels (SSCNet's occluded set).
struct SscCoarseMasks {
  std::vector<uint8_t> nonempty;
  std::vector<uint8_t> occluded;
};
SscCoarseMasks coarseEvaluationMasks(const std::vector<float>& tsdf);

/// Coarse voxels whose centre projects into the image at planar depth [min_range_m,
/// max_range_m]: the only voxels a prediction may be fused into.
std::vector<uint8_t> coarseViewMask(const SscVolume& volume, const CameraIntrinsics& K,
                                    const Transform& T_W_C, double min_range_m,
                                    double max_range_m);

}  // namespace foresight
