#pragma once
/// Depth noise of a structured-light RGB-D sensor (DESIGN.md §4): axial Gaussian noise with
/// sigma(z) = a + b (z - z0)^2 (Nguyen, Izadi, Lovell 2012) and dropout at grazing angles.
#include <cstdint>
#include <string>

#include "foresight/common/random.h"

namespace foresight {

struct DepthNoiseConfig {
  bool enabled = true;
  double sigma_a_m = 0.0012;
  double sigma_b_per_m = 0.0019;
  double sigma_z0_m = 0.4;
  /// Incidence angle (ray vs surface normal) where dropout starts, and where every pixel drops.
  double dropout_start_deg = 70.0;
  double dropout_full_deg = 88.0;

  void validate(const std::string& prefix) const;
};

/// Axial standard deviation at planar depth z (metres).
double axialSigma(const DepthNoiseConfig& config, double depth_m);

/// A standard normal draw from 48 bits of a hash: Box–Muller in float, 24 bits for the radius
/// (|n| ≤ 5.9) and 24 for the angle, cos(2πx) interpolated in a 4096-entry table (error < 3e-7).
/// It runs for every pixel: 9 ns against 32 ns for two hashes and double-precision log and cos in
/// a throw-away micro-benchmark on the 2-core machine (hashing included).
float standardNormalFromHash(uint64_t h);

/// The noise model with its per-config constants computed once.
class DepthNoiseModel {
 public:
  explicit DepthNoiseModel(const DepthNoiseConfig& config);
  /// Noisy depth of one pixel, a pure function of its inputs so that a frame does not depend on
  /// the thread schedule: `frame_hash` = Hash64Prefix(episode seed, frame index), computed once
  /// per frame; `pixel` counts. `cos_incidence` is |cos| of the angle between the ray and the
  /// surface normal. Returns 0 for a dropped pixel.
  float apply(float depth_m, double cos_incidence, const Hash64Prefix& frame_hash,
              uint64_t pixel) const;
  /// The same for n pixels in place (depth ≤ 0 is left alone), pixel i's noisy depth equal to
  /// apply(depth_m[i], cos_incidence[i], frame_hash, pixel[i]): one loop without calls, so
  /// the pixels' arithmetic overlaps (the camera noises each 16-ray packet at once).
  void apply(int n, float* depth_m, const float* cos_incidence, const uint64_t* pixel,
             const Hash64Prefix& frame_hash) const;

 private:
  float noisy(float depth_m, double cos_incidence, uint64_t h, const float* cosines) const;

  DepthNoiseConfig config_;
  double cos_dropout_start_;
};

}  // namespace foresight
