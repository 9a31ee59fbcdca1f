#pragma once
/// TSDF integration of depth frames into the measured map (Voxblox; DESIGN.md §5).
///
/// Two integrators with one update rule:
/// - ProjectiveTsdfIntegrator, the fast path: each voxel of the blocks the frame's rays reach
///   is projected into the image once and updated from its pixel (KinectFusion-style). For a
///   depth camera this is what Voxblox's "merged" integrator approximates — one update per voxel
///   per frame instead of one per ray — without the ray bundling. Multi-threaded over blocks;
///   the result does not depend on the thread count.
/// - RaycastTsdfIntegrator, the reference: every pixel's ray walks its voxels (Amanatides–Woo)
///   and updates each, like Voxblox's "simple" integrator. Single-threaded and slow on purpose.
#include <cmath>
#include <limits>
#include <string>

#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/image.h"
#include "foresight/mapping/tsdf_map.h"

namespace foresight {

enum class TsdfWeighting {
  kConstant,       ///< every measurement weighs 1
  kInverseSquare,  ///< 1 / z^2 of the measured depth (noise grows with z^2)
};

struct TsdfIntegratorConfig {
  /// Pixels with planar depth in [min, max] are surface measurements; deeper returns clear free
  /// space up to max_range_m (if carve_beyond_max_range); shallower or invalid ones are ignored.
  double min_range_m = 0.1;
  double max_range_m = 5.0;
  bool carve_beyond_max_range = true;
  TsdfWeighting weighting = TsdfWeighting::kInverseSquare;
  /// Behind the surface the weight falls linearly from `dropoff_epsilon_m` (<= 0: one voxel) to
  /// zero at the truncation distance.
  bool weight_dropoff = true;
  double dropoff_epsilon_m = 0.0;
  double max_weight = 1e4;
  /// Scale the along-ray distance by |cos| of the angle between the ray and the surface normal
  /// estimated from the depth image, so that distances are Euclidean for locally planar surfaces
  /// (Bylow et al. 2013's point-to-plane idea). Off: Voxblox's along-ray distance, which
  /// overestimates the distance by 1/cos at oblique views (RMSE 0.9 voxel vs 0.4 on the analytic
  /// room test).
  bool normal_projection = true;
  /// With normal projection: also update the voxel holding each measured point with the
  /// point-to-plane distance of its centre, so voxels that a surface only clips near an edge
  /// are not reported free (projective only).
  bool surface_point_updates = true;
  int num_threads = 2;

  void validate(const std::string& prefix) const;
};

/// Fuses one measurement into a voxel (weighted running average, capped weight); the colour
/// too unless `color` is null (the integrators blend it only inside the truncation band).
void fuseTsdfVoxel(float sdf, float weight, const Rgb* color, float max_weight, TsdfVoxel* voxel);

/// Cells of size `cell_m` a segment from `start_W` to `end_W` passes through, in order
/// (Amanatides & Woo 1987). `visit` returns false to stop. A template, so that the visitor
/// inlines: the planner's gain walks ~27k cells per viewpoint.
template <typename Visit>
void traverseCells(const Vec3d& start, const Vec3d& end, double s, const Visit& visit) {
  Vec3i cell = voxelIndexOf(start, s);
  const Vec3i last = voxelIndexOf(end, s);
  const Vec3d d = end - start;
  Vec3i step;
  Vec3d t_max, t_delta;
  for (int k = 0; k < 3; ++k) {
    step[k] = d[k] > 0 ? 1 : (d[k] < 0 ? -1 : 0);
    if (step[k] == 0) {
      t_max[k] = t_delta[k] = std::numeric_limits<double>::infinity();
    } else {
      const double boundary = (cell[k] + (step[k] > 0 ? 1 : 0)) * s;
      t_max[k] = (boundary - start[k]) / d[k];
      t_delta[k] = s / std::abs(d[k]);
    }
  }
  // At most one step per crossed plane: the cell count bounds the loop even with rounding.
  const int max_steps = (last - cell).cwiseAbs().sum() + 1;
  for (int i = 0; i < max_steps; ++i) {
    if (!visit(cell)) return;
    if (cell == last) return;
    int k = 0;
    if (t_max[1] < t_max[k]) k = 1;
    if (t_max[2] < t_max[k]) k = 2;
    if (t_max[k] > 1.0) return;
    cell[k] += step[k];
    t_max[k] += t_delta[k];
  }
}

class ProjectiveTsdfIntegrator {
 public:
  ProjectiveTsdfIntegrator(const TsdfIntegratorConfig& config, const CameraIntrinsics& intrinsics);
  /// Integrates `frame` (depth 0 or non-finite = invalid; colour optional: may be empty).
  void integrate(const RgbdFrame& frame, TsdfMap* map) const;
  const TsdfIntegratorConfig& config() const { return config_; }

 private:
  TsdfIntegratorConfig config_;
  CameraIntrinsics K_;
};

class RaycastTsdfIntegrator {
 public:
  RaycastTsdfIntegrator(const TsdfIntegratorConfig& config, const CameraIntrinsics& intrinsics);
  void integrate(const RgbdFrame& frame, TsdfMap* map) const;

 private:
  TsdfIntegratorConfig config_;
  CameraIntrinsics K_;
};

}  // namespace foresight
