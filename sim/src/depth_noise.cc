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

float standardNormalFromHash(uint64_t h) {
  const float u1 = float(h >> 40) * 0x1.0p-24f + 0x1.0p-25f;  // (0, 1), never 0
  const uint32_t angle = uint32_t(h >> 16) & 0xffffffu;        // the next 24 bits
  const uint32_t k = angle >> 12;
  const float f = float(angle & 0xfffu) * (1.0f / 4096.0f);
  const auto& t = cosineTable();
  const float c = t[k] + f * (t[k + 1] - t[k]);
  return std::sqrt(-2.0f * std::log(u1)) * c;
}

DepthNoiseModel::DepthNoiseModel(const DepthNoiseConfig& config)
    : config_(config), cos_dropout_start_(std::cos(config.dropout_start_deg * M_PI / 180.0)) {}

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
  const double n = standardNormalFromHash(Hash64Prefix::finish(h, 1));
  const double noisy = depth_m + axialSigma(config, depth_m) * n;
  return noisy > 0.0 ? float(noisy) : 0.0f;
}

}  // namespace foresight
