#include "foresight/pipeline/coverage_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foresight {

double coverageAuc(const CoverageCurve& curve, double window_s) {
  if (curve.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double end = window_s > 0 ? std::min(window_s, curve.back().first) : curve.back().first;
  if (!(end > 0)) return curve.front().second;
  double area = std::max(0.0, std::min(curve.front().first, end)) * curve.front().second;
  for (size_t i = 1; i < curve.size(); ++i) {
    const auto [t0, c0] = curve[i - 1];
    const auto [t1, c1] = curve[i];
    if (t0 >= end) break;
    if (t1 <= t0) continue;
    const double t_hi = std::min(t1, end);
    const double c_hi = c0 + (c1 - c0) * (t_hi - t0) / (t1 - t0);
    area += 0.5 * (c0 + c_hi) * (t_hi - t0);
  }
  return area / end;
}

double timeToCoverage(const CoverageCurve& curve, double coverage) {
  for (size_t i = 0; i < curve.size(); ++i) {
    if (!(curve[i].second >= coverage)) continue;
    if (i == 0) return curve[0].first;
    const auto [t0, c0] = curve[i - 1];
    const auto [t1, c1] = curve[i];
    return t0 + (t1 - t0) * (coverage - c0) / (c1 - c0);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double longestStall(const CoverageCurve& curve, double below, double min_gain) {
  double longest = 0, start = 0;
  bool in_stall = false;
  for (size_t i = 1; i < curve.size(); ++i) {
    const auto [t0, c0] = curve[i - 1];
    const auto [t1, c1] = curve[i];
    const bool stalled = c1 - c0 <= min_gain && c0 < below && c1 < below;
    if (stalled && !in_stall) start = t0;
    in_stall = stalled;
    if (stalled) longest = std::max(longest, t1 - start);
  }
  return longest;
}

}  // namespace foresight
