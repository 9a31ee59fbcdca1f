#include "foresight/sim/depth_noise.h"

#include <algorithm>
#include <array>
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

namespace {

constexpr int kCosineBins = 4096;

const std::array<float, kCosineBins + 1>& cosineTable() {
  static const std::array<float, kCosineBins + 1> table = [] {
    std::array<float, kCosineBins + 1> t{};
    for (int i = 0; i <= kCosineBins; ++i) t[size_t(i)] = float(std::cos(2.0 * M_PI * i / kCosineBins));
    return t;
  }();
  return table;
}

}  // namespace

namespace {

inline float standardNormal(uint64_t h, const float* table) {
  const float u1 = float(h >> 40) * 0x1.0p-24f + 0x1.0p-25f;  // (0, 1), never 0
  const uint32_t angle = uint32_t(h >> 16) & 0xffffffu;        // the next 24 bits
  const uint32_t k = angle >> 12;
  const float f = float(angle & 0xfffu) * (1.0f / 4096.0f);
  const float c = table[k] + f * (table[k + 1] - table[k]);
  return std::sqrt(-2.0f * std::log(u1)) * c;
}

}  // namespace

float standardNormalFromHash(uint64_t h) { return standardNormal(h, cosineTable().data()); }

DepthNoiseModel::DepthNoiseModel(const DepthNoiseConfig& config)
    : config_(config), cos_dropout_start_(std::cos(config.dropout_start_deg * M_PI / 180.0)) {}

// The one definition of a noisy pixel; inlined into both entry points, so that the batch loop
// runs without calls and several pixels' log/sqrt chains overlap.
inline float DepthNoiseModel::noisy(float depth_m, double cos_incidence, uint64_t h,
                                    const float* cosines) const {
  const DepthNoiseConfig& config = config_;
  // The angle is needed only inside the dropout band: compare cosines first (acos and its
  // callers were ~10 % of a noisy frame in perf).
  if (cos_incidence <= cos_dropout_start_) {
    const double angle_deg = std::acos(std::clamp(cos_incidence, 0.0, 1.0)) * 180.0 / M_PI;
    const double span = config.dropout_full_deg - config.dropout_start_deg;
    const double p_drop = span > 0.0 ? (angle_deg - config.dropout_start_deg) / span : 1.0;
    if (toUnit(Hash64Prefix::finish(h, 0)) < p_drop) return 0.0f;
  }
  const double n = standardNormal(Hash64Prefix::finish(h, 1), cosines);
  const double noisy = depth_m + axialSigma(config, depth_m) * n;
  return noisy > 0.0 ? float(noisy) : 0.0f;
}

float DepthNoiseModel::apply(float depth_m, double cos_incidence, const Hash64Prefix& frame_hash,
                             uint64_t pixel) const {
  if (!config_.enabled || depth_m <= 0.0f) return depth_m;
  return noisy(depth_m, cos_incidence, frame_hash.after(pixel), cosineTable().data());
}

void DepthNoiseModel::apply(int n, float* depth_m, const float* cos_incidence,
                            const uint64_t* pixel, const Hash64Prefix& frame_hash) const {
  if (!config_.enabled) return;
  const float* cosines = cosineTable().data();
  for (int i = 0; i < n; ++i) {
    if (depth_m[i] <= 0.0f) continue;
    depth_m[i] = noisy(depth_m[i], double(cos_incidence[i]), frame_hash.after(pixel[i]), cosines);
  }
}

}  // namespace foresight
