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
#include "foresight/common/enum_names.h"
#include "foresight/common/image.h"
#include "foresight/mapping/tsdf_map.h"

namespace foresight {

enum class TsdfWeighting {
  kConstant,       ///< every measurement weighs 1
  kInverseSquare,  ///< 1 / z^2 of the measured depth (noise grows with z^2)
};
inline constexpr EnumNameTable<TsdfWeighting, 2> kTsdfWeightingNames = {
    {{TsdfWeighting::kConstant, "constant"}, {TsdfWeighting::kInverseSquare, "inverse_square"}}};

struct TsdfIntegratorConfig {
  /// Pixels with planar depth in [min, max] are surface measurements; deeper returns clear free
  /// space up to max_range_m (if carve_beyond_max_range); shallower or invalid ones are ignored.
  double min_range_m = 0.1;
  double max_range_m = 5.0;
  bool carve_beyond_max_range = true;
  TsdfWeighting weighting = TsdfWeighting::kInverseSquare;
  /// Behind the surface the weight falls linearly from `dropoff_epsilon_m` (<= 0: one voxel) to
  /// zero at the truncation distance.
  /// Voxels farther than this behind the measured point along its ray are not updated (<= 0:
  /// no limit but the truncation, Voxblox's rule). With normal projection the truncation bounds
  /// the projected distance, so at a grazing view the band behind a surface reaches
  /// truncation / cos along the ray: a wall seen edge-on from a corridor then marks a metre of
  /// the room behind it occupied, and closes doorways beside it to the planner's check.
  double behind_surface_m = 0.24;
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
