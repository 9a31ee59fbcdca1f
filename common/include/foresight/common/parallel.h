#pragma once
/// The one fork-join helper of the CPU-bound kernels (TSDF integration, SSC encoding): a fixed
/// number of workers, each given its share index, so every result is a pure function of the
/// thread count and the data (no work stealing, no dynamic scheduling).
#include <cstdint>
#include <thread>
#include <utility>
#include <vector>

namespace foresight {

/// Runs body(k) for k in [0, threads) on that many threads (the caller's thread is one of them).
template <typename F>
void parallelFor(int threads, const F& body) {
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back([&, k] { body(k); });
  body(0);
  for (auto& t : pool) t.join();
}

/// The half-open share [begin, end) of `n` items that worker `k` of `threads` owns.
inline std::pair<int64_t, int64_t> shareOf(int64_t n, int k, int threads) {
  return {n * k / threads, n * (k + 1) / threads};
}

}  // namespace foresight
