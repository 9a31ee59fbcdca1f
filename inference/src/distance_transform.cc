#include "foresight/inference/distance_transform.h"

#include <algorithm>
#include <limits>

#include "foresight/common/check.h"
#include "foresight/common/parallel.h"

namespace foresight {
namespace {

// One 1-D pass in place over f[0, n): f(q) <- min_p f(p) + (q − p)², ignoring far entries, and
// dropping results at or above the truncation. v, z are scratch of n and n + 1 entries.
void envelope1d(float* f, int n, float truncation_sq, std::vector<int>& v, std::vector<double>& z,
                std::vector<float>& out) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= truncation_sq) continue;
    const double fq = double(f[q]) + double(q) * q;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    // z[0] = -inf stops the loop at k = 0 at the latest.
    auto intersect = [&](int p) {
      return (fq - (double(f[p]) + double(p) * p)) / (2.0 * (q - p));
    };
    double s = intersect(v[size_t(k)]);
    while (s <= z[size_t(k)]) {
      --k;
      s = intersect(v[size_t(k)]);
    }
    ++k;
    v[size_t(k)] = q;
    z[size_t(k)] = s;
    z[size_t(k) + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) out[size_t(q)] = kFarSquaredDistance;
  } else {
    int j = 0;
    for (int q = 0; q < n; ++q) {
      while (z[size_t(j) + 1] < q) ++j;
      const int p = v[size_t(j)];
      const float d = float(double(q - p) * (q - p) + f[p]);
      out[size_t(q)] = d < truncation_sq ? d : kFarSquaredDistance;
    }
  }
  std::copy(out.begin(), out.begin() + n, f);
}

}  // namespace

std::vector<float> squaredDistanceTransform(const std::vector<uint8_t>& seed,
                                            const std::array<int, 3>& dims, float truncation_sq,
                                            int threads) {
  const int64_t count = int64_t(dims[0]) * dims[1] * dims[2];
  FORESIGHT_CHECK(int64_t(seed.size()) == count, "seed volume size does not match its dims");
  FORESIGHT_CHECK(threads >= 1, "need at least one thread");
  std::vector<float> d(static_cast<size_t>(count));
  for (int64_t i = 0; i < count; ++i) d[size_t(i)] = seed[size_t(i)] ? 0.0f : kFarSquaredDistance;

  const std::array<int64_t, 3> stride = {int64_t(dims[1]) * dims[2], dims[2], 1};
  // Pass along axis `ax`: every line is the set of voxels that differ only in that coordinate.
  for (int ax = 2; ax >= 0; --ax) {
    const int n = dims[size_t(ax)];
    const int o1 = ax == 0 ? 1 : 0, o2 = ax == 2 ? 1 : 2;
    const int64_t lines = int64_t(dims[size_t(o1)]) * dims[size_t(o2)];
    parallelFor(threads, [&](int t) {
      std::vector<int> v(static_cast<size_t>(n));
      std::vector<double> z(static_cast<size_t>(n) + 1);
      std::vector<float> line(static_cast<size_t>(n)), out(static_cast<size_t>(n));
      const auto [begin, end] = shareOf(lines, t, threads);
      for (int64_t l = begin; l < end; ++l) {
        const int64_t i1 = l / dims[size_t(o2)], i2 = l % dims[size_t(o2)];
        const int64_t base = i1 * stride[size_t(o1)] + i2 * stride[size_t(o2)];
        const int64_t s = stride[size_t(ax)];
        for (int q = 0; q < n; ++q) line[size_t(q)] = d[size_t(base + q * s)];
        envelope1d(line.data(), n, truncation_sq, v, z, out);
        for (int q = 0; q < n; ++q) d[size_t(base + q * s)] = line[size_t(q)];
      }
    });
  }
  return d;
}

}  // namespace foresight
