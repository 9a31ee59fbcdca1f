#include "foresight/planning/frontier_route.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "foresight/common/check.h"

namespace foresight {

void FrontierRouteConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".cell_m", cell_m, 0.05, 2.0);
  requireInRange(prefix + ".min_cluster_cells", min_cluster_cells, 1, 100000);
  requireInRange(prefix + ".min_distance_m", min_distance_m, 0.0, 100.0);
  requireInRange(prefix + ".max_route_m", max_route_m, 1.0, 10000.0);
  requireInRange(prefix + ".reached_radius_m", reached_radius_m, 0.0, 100.0);
}

namespace {

// The coarse grid over the search box: cells indexed x fastest; each cell's traversability is
// checked on first use (most of a large house is never reached within the route radius).
class CoarseGrid {
 public:
  CoarseGrid(const Aabb& box, double cell) : lo_(box.min), cell_(cell) {
    for (int k = 0; k < 3; ++k) {
      n_[k] = std::max(1, int(std::floor((box.max[k] - box.min[k]) / cell)));
    }
    state_.assign(size_t(n_[0]) * size_t(n_[1]) * size_t(n_[2]), kUnchecked);
  }
  int size() const { return int(state_.size()); }
  bool inside(const Vec3i& c) const {
    return c.x() >= 0 && c.y() >= 0 && c.z() >= 0 && c.x() < n_[0] && c.y() < n_[1] && c.z() < n_[2];
  }
  int index(const Vec3i& c) const { return (c.z() * n_[1] + c.y()) * n_[0] + c.x(); }
  Vec3i cellOf(int i) const { return Vec3i(i % n_[0], (i / n_[0]) % n_[1], i / (n_[0] * n_[1])); }
  Vec3d center(const Vec3i& c) const { return lo_ + (c.cast<double>() + Vec3d::Constant(0.5)) * cell_; }
  Vec3i nearest(const Vec3d& p) const {
    Vec3i c;
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(int(std::floor((p[k] - lo_[k]) / cell_)), 0, n_[k] - 1);
    return c;
  }
  /// Checked lazily with `check`.
  bool traversable(int i, const std::function<bool(const Vec3d&)>& check, int* checks) {
    if (state_[size_t(i)] == kUnchecked) {
      ++*checks;
      state_[size_t(i)] = check(center(cellOf(i))) ? kFree : kBlocked;
    }
    return state_[size_t(i)] == kFree;
  }
  void setFree(int i) { state_[size_t(i)] = kFree; }

 private:
  enum : uint8_t { kUnchecked, kFree, kBlocked };
  Vec3d lo_;
  double cell_;
  int n_[3] = {1, 1, 1};
  std::vector<uint8_t> state_;
};

}  // namespace

std::optional<FrontierRoute> routeToFrontier(const MapView& view, const Vec3d& from,
                                             const Aabb& extent, double min_z, double max_z,
                                             const TraversabilityConfig& tc,
                                             const FrontierRouteConfig& config,
                                             const std::vector<Vec3d>& reached) {
  if (extent.empty()) return std::nullopt;
  Aabb box = extent;
  box.min.z() = min_z;
  box.max.z() = max_z;
  if (!(box.max.x() > box.min.x() && box.max.y() > box.min.y() && box.max.z() > box.min.z())) {
    return std::nullopt;
  }
  CoarseGrid grid(box, config.cell_m);
  FrontierRoute route;
  auto check = [&](const Vec3d& p) { return pointTraversable(view, p, from, tc); };
  const int start = grid.index(grid.nearest(from));
  grid.setFree(start);  // the vehicle is there; its first leg is checked from `from` itself
  // Frontier: a traversable cell with UNKNOWN space just beyond its checked sphere in a
  // horizontal direction (probed half a cell and a whole cell past the check radius, so that
  // one cell of every row meets the band; floor and ceiling are not frontiers).
  const double reach = tc.checkRadiusM();
  auto frontier = [&](const Vec3i& c) {
    const Vec3d p = grid.center(c);
    for (const Vec3d& d : {Vec3d(1, 0, 0), Vec3d(-1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, -1, 0)}) {
      for (double r : {reach + 0.5 * config.cell_m, reach + config.cell_m}) {
        if (view.state(voxelIndexOf(p + r * d, view.voxelSizeM())) == VoxelState::kUnknown) return true;
      }
    }
    return false;
  };
  // Dijkstra over 26-connected traversable cells.
  std::vector<double> dist(size_t(grid.size()), std::numeric_limits<double>::infinity());
  std::vector<int> parent(size_t(grid.size()), -1);
  std::vector<uint8_t> is_frontier(size_t(grid.size()), 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[size_t(start)] = 0;
  open.emplace(0.0, start);
  std::vector<int> frontiers;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[size_t(i)]) continue;
    const Vec3i c = grid.cellOf(i);
    if (i != start && frontier(c)) {
      is_frontier[size_t(i)] = 1;
      frontiers.push_back(i);
      continue;  // a route ends at the frontier; it does not pass through unknown's edge
    }
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          const Vec3i n = c + Vec3i(dx, dy, dz);
          if (!grid.inside(n)) continue;
          const int j = grid.index(n);
          const double nd = d + config.cell_m * std::sqrt(double(dx * dx + dy * dy + dz * dz));
          if (nd >= dist[size_t(j)] || nd > config.max_route_m) continue;
          if (!grid.traversable(j, check, &route.cells_checked)) continue;
          dist[size_t(j)] = nd;
          parent[size_t(j)] = i;
          open.emplace(nd, j);
        }
      }
    }
  }
  // Clusters of frontier cells (26-connected), each scored by its size over its route length.
  std::vector<int> cluster(size_t(grid.size()), -1);
  int best_goal = -1;
  double best_score = -1;
  int best_size = 0;
  for (int f : frontiers) {
    if (cluster[size_t(f)] >= 0) continue;
    std::vector<int> members = {f};
    cluster[size_t(f)] = f;
    for (size_t k = 0; k < members.size(); ++k) {
      const Vec3i c = grid.cellOf(members[k]);
      for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const Vec3i n = c + Vec3i(dx, dy, dz);
            if (!grid.inside(n)) continue;
            const int j = grid.index(n);
            if (is_frontier[size_t(j)] && cluster[size_t(j)] < 0) {
              cluster[size_t(j)] = f;
              members.push_back(j);
            }
          }
        }
      }
    }
    if (int(members.size()) < config.min_cluster_cells) continue;
    int goal = members.front();
    for (int m : members) {
      if (dist[size_t(m)] < dist[size_t(goal)]) goal = m;
    }
    if (dist[size_t(goal)] < config.min_distance_m) continue;
    const Vec3d g = grid.center(grid.cellOf(goal));
    bool done_before = false;
    for (const Vec3d& r : reached) done_before |= (r - g).norm() < config.reached_radius_m;
    if (done_before) continue;
    const double score = double(members.size()) / (1.0 + dist[size_t(goal)]);
    if (score > best_score) best_score = score, best_goal = goal, best_size = int(members.size());
  }
  if (best_goal < 0) return std::nullopt;
  // The grid path, then its corners cut: from each waypoint, the farthest later one whose
  // straight leg passes the full check.
  std::vector<Vec3d> path;
  for (int i = best_goal; i != start; i = parent[size_t(i)]) path.push_back(grid.center(grid.cellOf(i)));
  std::reverse(path.begin(), path.end());
  Vec3d at = from;
  size_t k = 0;
  while (k < path.size()) {
    size_t next = k;
    for (size_t j = path.size(); j-- > k + 1;) {
      if (traversableFraction(view, at, path[j], from, tc) >= 1.0) {
        next = j;
        break;
      }
    }
    route.length_m += (path[next] - at).norm();
    at = path[next];
    route.waypoints.push_back(at);
    k = next + 1;
  }
  route.cluster_cells = best_size;
  return route;
}

}  // namespace foresight
