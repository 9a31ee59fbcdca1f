#include "foresight/planning/frontier_route.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "foresight/common/check.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/mapping/voxel_ray.h"

namespace foresight {

void FrontierRouteConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".cell_m", cell_m, 0.05, 2.0);
  requireInRange(prefix + ".min_cluster_cells", min_cluster_cells, 1, 100000);
  requireInRange(prefix + ".min_distance_m", min_distance_m, 0.0, 100.0);
  requireInRange(prefix + ".max_route_m", max_route_m, 1.0, 10000.0);
  requireInRange(prefix + ".reached_radius_m", reached_radius_m, 0.0, 100.0);
  requireInRange(prefix + ".abandon_after_drops", abandon_after_drops, 0, 1000);
  requireInRange(prefix + ".max_route_searches", max_route_searches, 1, 10000);
  requireInRange(prefix + ".sight_m", sight_m, 0.1, 20.0);
  requireInRange(prefix + ".unknown_run", unknown_run, 1, 100);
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
  /// Checked lazily with `check`: at the cell's centre and, with `shift`, where the centre
  /// fails, at points shifted from it along x or y by 1/5 and 2/5 of a cell (nearest first);
  /// the first point that passes stands for the cell (point()).
  bool traversable(int i, const std::function<bool(const Vec3d&)>& check, bool shift,
                   int* checks) {
    if (state_[size_t(i)] == kUnchecked) {
      const Vec3d c = center(cellOf(i));
      state_[size_t(i)] = kBlocked;
      ++*checks;
      if (check(c)) {
        state_[size_t(i)] = kFree;
      } else if (shift) {
        for (int step = 1; step <= 2 && state_[size_t(i)] == kBlocked; ++step) {
          for (int k = 0; k < 4; ++k) {
            const double d = (k % 2 ? -1.0 : 1.0) * step * cell_ / 5.0;
            const Vec3d p = c + (k < 2 ? Vec3d(d, 0, 0) : Vec3d(0, d, 0));
            ++*checks;
            if (check(p)) {
              state_[size_t(i)] = kFree;
              shifted_[i] = p;
              break;
            }
          }
        }
      }
    }
    return state_[size_t(i)] == kFree;
  }
  void setFree(int i) { state_[size_t(i)] = kFree; }
  /// The point that stands for cell i: its centre, or the shifted point that passed the check.
  Vec3d point(int i) const {
    const auto it = shifted_.find(i);
    return it != shifted_.end() ? it->second : center(cellOf(i));
  }

 private:
  enum : uint8_t { kUnchecked, kFree, kBlocked };
  Vec3d lo_;
  double cell_;
  int n_[3] = {1, 1, 1};
  std::vector<uint8_t> state_;
  std::unordered_map<int, Vec3d> shifted_;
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
  // Frontier: a traversable cell that looks into unknown space (FrontierRouteConfig::sight_m).
  // An earlier rule probed fixed distances past the checked sphere, which called the unknown
  // inside and behind every wall a frontier; a line of sight stops at the wall.
  MapViewReader reader(view);
  const double voxel = view.voxelSizeM();
  // Walks the 8 horizontal lines of sight from `p` until a surface or sight_m, calling
  // `unknown(v)` for every UNKNOWN voxel met; true if a line met `unknown_run` in a row (with
  // `first_run_only`, it returns there).
  auto look = [&](const Vec3d& p, bool first_run_only, const auto& unknown) {
    bool sees = false;
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      const Vec3d end = p + config.sight_m * Vec3d(std::cos(a), std::sin(a), 0.0);
      int run = 0;
      traverseCells(p, end, voxel, [&](const Vec3i& v) {
        const VoxelState state = reader.state(v);
        if (state == VoxelState::kOccupied) return false;
        if (state == VoxelState::kUnknown) {
          unknown(v);
          sees |= ++run >= config.unknown_run;
        } else {
          run = 0;
        }
        return !(first_run_only && sees);
      });
      if (first_run_only && sees) return true;
    }
    return sees;
  };
  // Whether a cell is a frontier, decided once per cell (searches after the first reuse it).
  std::vector<int8_t> frontier_state(size_t(grid.size()), -1);
  auto frontier = [&](int i) {
    if (frontier_state[size_t(i)] < 0) {
      frontier_state[size_t(i)] = look(grid.point(i), true, [](const Vec3i&) {});
    }
    return frontier_state[size_t(i)] == 1;
  };
  // Grid steps whose straight leg failed the vehicle's check (validate_legs), both directions.
  std::unordered_set<uint64_t> failed_steps;
  auto stepKey = [&](int i, int j) { return uint64_t(i) * uint64_t(grid.size()) + uint64_t(j); };
  // A leg as the vehicle checks it before flying it: from where it will stand (validate_legs),
  // or (the behaviour before that key) as traversable from `from`.
  auto legPasses = [&](const Vec3d& a, const Vec3d& b) {
    if (!config.validate_legs) return traversableFraction(view, a, b, from, tc) >= 1.0;
    return pointKnownFree(view, b, a, tc) && traversableFraction(view, a, b, a, tc) >= 1.0;
  };
  const int searches = config.validate_legs ? config.max_route_searches : 1;
  for (int search = 0; search < searches; ++search) {
    ++route.searches;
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
      if (i != start && frontier(i)) {
        is_frontier[size_t(i)] = 1;
        frontiers.push_back(i);
        // Searched on through: a cluster is the whole band of cells that see its unknown space,
        // not just the shell the search meets first (which stands sight_m back and sees little).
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
            if (!grid.traversable(j, check, config.shift_cells, &route.cells_checked)) continue;
            if (!failed_steps.empty() && failed_steps.count(stepKey(i, j))) continue;
            dist[size_t(j)] = nd;
            parent[size_t(j)] = i;
            open.emplace(nd, j);
          }
        }
      }
    }
    // Clusters of frontier cells (26-connected), each scored by the distinct UNKNOWN voxels its
    // cells' lines of sight meet, over the route length to its nearest cell.
    std::vector<int> cluster(size_t(grid.size()), -1);
    int best_goal = -1;
    double best_score = -1;
    int best_size = 0, best_unknown = 0;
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
      const Vec3d g = grid.point(goal);
      bool done_before = false;
      for (const Vec3d& r : reached) done_before |= (r - g).norm() < config.reached_radius_m;
      if (done_before) continue;
      std::unordered_set<Vec3i, BlockIndexHash> unknown;
      for (int m : members) {
        look(grid.point(m), false, [&](const Vec3i& v) { unknown.insert(v); });
      }
      const double score = double(unknown.size()) / (1.0 + dist[size_t(goal)]);
      if (score > best_score) {
        best_score = score, best_goal = goal, best_size = int(members.size());
        best_unknown = int(unknown.size());
      }
    }
    if (best_goal < 0) return std::nullopt;
    // The grid path, then its corners cut: from each waypoint, the farthest later one whose
    // straight leg passes the check. Without validate_legs the next cell is kept unchecked where
    // no leg passes; with it, that step is taken out of the grid and the route searched again.
    std::vector<int> cells;
    for (int i = best_goal; i != start; i = parent[size_t(i)]) cells.push_back(i);
    std::reverse(cells.begin(), cells.end());
    route.waypoints.clear();
    route.length_m = 0;
    Vec3d at = from;
    int at_cell = start;
    size_t k = 0;
    bool failed = false;
    while (k < cells.size()) {
      size_t next = k;
      bool passes = false;
      for (size_t j = cells.size(); j-- > k + (config.validate_legs ? 0 : 1);) {
        if (legPasses(at, grid.point(cells[j]))) {
          next = j;
          passes = true;
          break;
        }
      }
      if (!passes && config.validate_legs) {
        failed_steps.insert(stepKey(at_cell, cells[k]));
        failed_steps.insert(stepKey(cells[k], at_cell));
        failed = true;
        break;
      }
      const Vec3d to = grid.point(cells[next]);
      route.length_m += (to - at).norm();
      at = to;
      at_cell = cells[next];
      route.waypoints.push_back(at);
      k = next + 1;
    }
    if (failed) continue;
    route.cluster_cells = best_size;
    route.unknown_seen = best_unknown;
    return route;
  }
  return std::nullopt;
}

}  // namespace foresight
