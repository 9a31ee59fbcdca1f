#include "foresight/sim/depth_noise.h"

#include <algorithm>
#include <cmath>

#include "foresight/common/check.h"
#include "foresight/common/random.h"

namespace foresight {

void DepthNoiseConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".sigma_a_m", sigma_a_m, 0.0, 0.1);
  requireInRange(prefix + ".sigma_b_per_m", sigma_b_per_m, 0.0, 0.1);
  requireInRange(prefix + ".sigma_z0_m", sigma_z0_m, 0.0, 5.0);
  requireInRange(prefix + ".dropout_start_deg", dropout_start_deg, 0.0, 90.0);
  requireInRange(prefix + ".dropout_full_deg", dropout_full_deg, dropout_start_deg, 90.0);
}

double axialSigma(const DepthNoiseConfig& config, double depth_m) {
  const double dz = depth_m - config.sigma_z0_m;
  return config.sigma_a_m + config.sigma_b_per_m * dz * dz;
}

DepthNoiseModel::DepthNoiseModel(const DepthNoiseConfig& config)
    : config_(config), cos_dropout_start_(std::cos(config.dropout_start_deg * M_PI / 180.0)) {}

float DepthNoiseModel::apply(float depth_m, double cos_incidence, uint64_t seed, uint64_t frame,
                             uint64_t pixel) const {
  return apply(depth_m, cos_incidence, Hash64Prefix(seed, frame), pixel);
}

float DepthNoiseModel::apply(float depth_m, double cos_incidence, const Hash64Prefix& frame_hash,
                             uint64_t pixel) const {
  const DepthNoiseConfig& config = config_;
  if (!config.enabled || depth_m <= 0.0f) return depth_m;
  const uint64_t h = frame_hash.after(pixel);
  // The angle is needed only inside the dropout band: compare cosines first (acos and its
  // callers were ~10 % of a noisy frame in perf).
  if (cos_incidence <= cos_dropout_start_) {
    const double angle_deg = std::acos(std::clamp(cos_incidence, 0.0, 1.0)) * 180.0 / M_PI;
    const double span = config.dropout_full_deg - config.dropout_start_deg;
    const double p_drop = span > 0.0 ? (angle_deg - config.dropout_start_deg) / span : 1.0;
    if (toUnit(Hash64Prefix::finish(h, 0)) < p_drop) return 0.0f;
  }
  double u1 = toUnit(Hash64Prefix::finish(h, 1));
  const double u2 = toUnit(Hash64Prefix::finish(h, 2));
  if (u1 <= 0.0) u1 = 0x1.0p-53;
  const double n = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  const double noisy = depth_m + axialSigma(config, depth_m) * n;
  return noisy > 0.0 ? float(noisy) : 0.0f;
}

}  // namespace foresight
