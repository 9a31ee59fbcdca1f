#include "foresight/planning/informative_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "foresight/common/check.h"

namespace foresight {

void PlannerConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".expansions_per_decision", expansions_per_decision, 1, 100000);
  requireInRange(prefix + ".max_extension_m", max_extension_m, 0.2, 50.0);
  requireInRange(prefix + ".min_extension_m", min_extension_m, 0.0, max_extension_m);
  requireInRange(prefix + ".density_radius_m", density_radius_m, 0.0, 10.0);
  requireInRange(prefix + ".near_radius_m", near_radius_m, 0.0, 50.0);
  requireInRange(prefix + ".crop_margin_m", crop_margin_m, 0.0, 5.0);
  requireInRange(prefix + ".yaw_samples", yaw_samples, 1, 360);
  requireInRange(prefix + ".min_height_m", min_height_m, 0.0, 20.0);
  requireAbove(prefix + ".max_height_m", max_height_m, min_height_m);
  requireInRange(prefix + ".min_value", min_value, 0.0, 1e9);
  if (crumb_value >= 0) requireInRange(prefix + ".crumb_value", crumb_value, 0.0, min_value);
  requireInRange(prefix + ".crumb_near_goal_m", crumb_near_goal_m, 0.0, 1000.0);
  requireInRange(prefix + ".turns_before_route", turns_before_route, 0, 64);
  requireInRange(prefix + ".max_tree_nodes", max_tree_nodes, 2, 1000000);
  requireInRange(prefix + ".global_expansions_per_decision", global_expansions_per_decision, 1,
                 100000);
  frontier_route.validate(prefix + ".frontier_route");
  limits.validate(prefix + ".limits");
  traversability.validate(prefix + ".traversability");
  gain.validate(prefix + ".gain");
}

std::string decisionKindName(PlannerDecision::Kind k) {
  switch (k) {
    case PlannerDecision::Kind::kExplore: return "explore";
    case PlannerDecision::Kind::kRotate: return "rotate";
    case PlannerDecision::Kind::kBacktrack: return "backtrack";
    case PlannerDecision::Kind::kRoute: return "route";
    case PlannerDecision::Kind::kDone: return "done";
  }
  return "?";
}

std::string counterfactualName(PlannerDecision::Counterfactual c) {
  switch (c) {
    case PlannerDecision::Counterfactual::kNone: return "";
    case PlannerDecision::Counterfactual::kSame: return "same";
    case PlannerDecision::Counterfactual::kOtherBranchSameStart: return "other_branch_same_start";
    case PlannerDecision::Counterfactual::kOther: return "other";
    case PlannerDecision::Counterfactual::kWouldNotFly: return "would_not_fly";
  }
  return "?";
}

InformativePlanner::InformativePlanner(const PlannerConfig& config,
                                       const CameraIntrinsics& intrinsics, uint64_t seed)
    : config_(config), intrinsics_(intrinsics), rng_(hash64(seed, 0x706c616eu)) {
  config.validate("planner");
}

void InformativePlanner::evaluate(Node* n, const PlanningMaps& maps) const {
  const ViewpointGain g(maps, n->position, intrinsics_, config_.gain);
  // The viewpoint's yaw is the best of the sampled directions.
  n->yaw = g.bestYaw(config_.yaw_samples, &n->gain);
  n->gain_total = n->gain.total(config_.gain);
  if (maps.predicted) n->conventional_gain = g.bestConventional(config_.yaw_samples);
}

void InformativePlanner::instrument(int best, int child, std::pair<int, double> conventional,
                                    PlannerDecision* d) const {
  double completion = 0, total = 0;
  for (int k = best; k > 0; k = nodes_[size_t(k)].parent) {
    completion += nodes_[size_t(k)].gain.completionPart(config_.gain);
    total += nodes_[size_t(k)].gain_total;
  }
  d->completion_share = total > 0 ? completion / total : 0.0;
  const auto [conv_best, conv_value] = conventional;
  using C = PlannerDecision::Counterfactual;
  if (conv_best < 0 || conv_value < config_.min_value) {
    d->conventional = C::kWouldNotFly;
    return;
  }
  if (conv_best == best) {
    d->conventional = C::kSame;
    return;
  }
  int conv_child = conv_best;
  while (nodes_[size_t(conv_child)].parent != 0) conv_child = nodes_[size_t(conv_child)].parent;
  d->conventional = conv_child == child ? C::kOtherBranchSameStart : C::kOther;
}

std::pair<int, double> InformativePlanner::conventionalBest() const {
  // The conventional gain on the same tree: branch sums of its counts over the same times.
  int conv_best = -1;
  double conv_value = -1;
  for (size_t i = 1; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (!n.alive || n.branch_time <= 0) continue;
    // Parents precede children except after rewiring: sum along the chain.
    double sum = 0;
    for (int k = int(i); k > 0; k = nodes_[size_t(k)].parent) sum += nodes_[size_t(k)].conventional_gain;
    const double value = config_.gain.alpha * sum / n.branch_time;
    if (value > conv_value) conv_value = value, conv_best = int(i);
  }
  return {conv_best, conv_value};
}

void InformativePlanner::updateBranch(int i) {
  Node& n = nodes_[size_t(i)];
  if (n.parent < 0) {
    n.branch_gain = n.branch_time = 0;
    return;
  }
  const Node& p = nodes_[size_t(n.parent)];
  n.branch_gain = p.branch_gain + n.gain_total;
  n.branch_time = p.branch_time + n.segment.duration();
}

bool InformativePlanner::connect(int parent, const Vec3d& p, double yaw, const PlanningMaps& maps,
                                 const Vec3d& current, TrajectorySegment* out) const {
  const Node& from = nodes_[size_t(parent)];
  // The segment may cross unknown space within the clearing radius (leaving an unseen spot);
  // its end must be known free: a viewpoint chosen inside the clearing radius but in unseen
  // space (beside or behind the camera) flew the vehicle into walls it had never measured.
  if (!pointKnownFree(*maps.traversability, p, current, config_.traversability) ||
      traversableFraction(*maps.traversability, from.position, p, current,
                          config_.traversability) < 1.0) {
    return false;
  }
  *out = TrajectorySegment(from.position, from.yaw, p, yaw, config_.limits);
  return true;
}

bool InformativePlanner::expand(const PlanningMaps& maps, const Vec3d& current,
                                const Aabb* global_box) {
  const Node& root = nodes_.front();
  const double r = config_.max_extension_m;
  // Drawn z, y, x: the order in which GCC evaluated the three constructor arguments this
  // replaced (the order is unspecified in C++), so the same seed gives the same trees as before.
  const double z = rng_.uniform(config_.min_height_m, config_.max_height_m);
  const double y = global_box ? rng_.uniform(global_box->min.y(), global_box->max.y())
                              : root.position.y() + rng_.uniform(-r, r);
  const double x = global_box ? rng_.uniform(global_box->min.x(), global_box->max.x())
                              : root.position.x() + rng_.uniform(-r, r);
  const Vec3d target(x, y, z);
  // Nearest node, then steer: at most max_extension, cropped before the first blocked point.
  int nearest = -1;
  double best = 1e300;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (!nodes_[i].alive) continue;
    const double d = (nodes_[i].position - target).squaredNorm();
    if (d < best) best = d, nearest = int(i);
  }
  const Vec3d from = nodes_[size_t(nearest)].position;
  Vec3d dir = target - from;
  double len = dir.norm();
  if (len < 1e-6) return false;
  dir /= len;
  len = std::min(len, config_.max_extension_m);
  const double f = traversableFraction(*maps.traversability, from, from + dir * len, current,
                                       config_.traversability);
  if (f < 1.0) len = f * len - config_.crop_margin_m;
  if (len < config_.min_extension_m) return false;
  const Vec3d p = from + dir * len;
  for (const Node& n : nodes_) {
    if (n.alive && (n.position - p).norm() < config_.density_radius_m) return false;
  }
  Node node;
  node.position = p;
  evaluate(&node, maps);
  // Best parent: the near node (the nearest among them at least) giving the best branch value.
  int parent = -1;
  double best_value = -1;
  TrajectorySegment best_segment;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& c = nodes_[i];
    if (!c.alive) continue;
    if (int(i) != nearest && (c.position - p).norm() > config_.near_radius_m) continue;
    TrajectorySegment seg;
    if (!connect(int(i), p, node.yaw, maps, current, &seg)) continue;
    const double value = (c.branch_gain + node.gain_total) / (c.branch_time + seg.duration());
    if (value > best_value) best_value = value, parent = int(i), best_segment = seg;
  }
  if (parent < 0) return false;
  node.parent = parent;
  node.segment = best_segment;
  nodes_.push_back(node);
  const int added = int(nodes_.size()) - 1;
  updateBranch(added);
  // Rewire near nodes through the new one when that raises their branch value.
  for (size_t i = 1; i + 1 < nodes_.size(); ++i) {
    Node& c = nodes_[i];
    if (!c.alive || (c.position - p).norm() > config_.near_radius_m) continue;
    // Never rewire an ancestor of the new node (no cycles).
    bool ancestor = false;
    for (int a = added; a >= 0; a = nodes_[size_t(a)].parent) ancestor |= a == int(i);
    if (ancestor) continue;
    TrajectorySegment seg;
    if (!connect(added, c.position, c.yaw, maps, current, &seg)) continue;
    const double old_value = c.branch_gain / c.branch_time;
    const Node& nn = nodes_[size_t(added)];
    const double new_value = (nn.branch_gain + c.gain_total) / (nn.branch_time + seg.duration());
    if (new_value > old_value) {
      c.parent = added;
      c.segment = seg;
      // Update the subtree's sums (children follow their parents in index order only
      // partially, so walk until nothing changes).
      std::function<void(int)> refresh = [&](int k) {
        updateBranch(k);
        for (size_t j = 1; j < nodes_.size(); ++j) {
          if (nodes_[j].alive && nodes_[j].parent == k) refresh(int(j));
        }
      };
      refresh(int(i));
    }
  }
  return true;
}

void InformativePlanner::keepSubtree(int child, const Vec3d& position, double yaw,
                                     const PlanningMaps& maps) {
  std::vector<Node> old = std::move(nodes_);
  nodes_.clear();
  Node root;
  root.position = position;
  root.yaw = yaw;
  nodes_.push_back(root);
  if (child < 0) return;
  // Re-add the executed child's descendants (breadth first), re-checked against the new maps;
  // a branch that is no longer traversable is dropped with everything below it.
  std::vector<std::vector<int>> children(old.size());
  for (size_t j = 0; j < old.size(); ++j) {
    if (old[j].alive && old[j].parent >= 0) children[size_t(old[j].parent)].push_back(int(j));
  }
  std::vector<std::pair<int, int>> queue;  // (old index, new parent index)
  for (int c : children[size_t(child)]) queue.emplace_back(c, 0);
  for (size_t q = 0; q < queue.size() && int(nodes_.size()) < config_.max_tree_nodes; ++q) {
    const auto [j, parent] = queue[q];
    Node n;
    n.position = old[size_t(j)].position;
    evaluate(&n, maps);
    TrajectorySegment seg;
    if (!connect(parent, n.position, n.yaw, maps, position, &seg)) continue;
    n.parent = parent;
    n.segment = seg;
    nodes_.push_back(n);
    const int index = int(nodes_.size()) - 1;
    updateBranch(index);
    for (int c : children[size_t(j)]) queue.emplace_back(c, index);
  }
}

PlannerDecision InformativePlanner::plan(const Vec3d& position, double yaw,
                                         const PlanningMaps& maps) {
  FORESIGHT_CHECK(maps.measured && maps.traversability && maps.information,
                  "planning needs the measured map and both views");
  // The executed child's subtree is re-rooted and re-checked here, on the maps of this
  // decision: done at the last decision, its gains were those from before the segment was
  // flown, and the planner kept choosing branches whose space it had just seen.
  if (executed_child_ >= 0) {
    const Node c = nodes_[size_t(executed_child_)];
    keepSubtree(executed_child_, c.position, c.segment.endYaw(), maps);
    executed_child_ = -1;
  }
  if (nodes_.empty() || (nodes_.front().position - position).norm() > 1e-3) {
    keepSubtree(-1, position, yaw, maps);
  }
  nodes_.front().yaw = yaw;
  PlannerDecision d;
  // Semi-local sampling around the vehicle; global (over the explored volume) while it turns
  // in place because the local tree had nothing worth flying.
  Aabb extent;
  if (config_.global_sampling && rotations_without_gain_ > 0) {
    extent = maps.measured->layer().boundsM();
  }
  const bool global = !extent.empty();
  const int expansions =
      global ? config_.global_expansions_per_decision : config_.expansions_per_decision;
  for (int e = 0; e < expansions && int(nodes_.size()) < config_.max_tree_nodes; ++e) {
    d.expansions_added += expand(maps, position, global ? &extent : nullptr);
  }
  d.tree_nodes = int(nodes_.size());
  // The best branch by value; its first segment is executed.
  int best = -1;
  double best_value = -1;
  for (size_t i = 1; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (!n.alive || n.branch_time <= 0) continue;
    const double value = n.branch_gain / n.branch_time;
    if (value > best_value) best_value = value, best = int(i);
  }
  // The conventional count's best branch on this tree (the nodes hold it where a predicted map
  // exists): the instrumentation's counterfactual and, with stop_gain conventional, the value
  // that decides whether anything is worth flying. Computed once per decision.
  const std::pair<int, double> conventional =
      maps.predicted ? conventionalBest() : std::pair<int, double>(-1, -1.0);
  auto takeBranch = [&] {
    int child = best;
    while (nodes_[size_t(child)].parent != 0) child = nodes_[size_t(child)].parent;
    const Node c = nodes_[size_t(child)];
    d.kind = PlannerDecision::Kind::kExplore;
    d.segment = c.segment;
    d.value = best_value;
    d.gain = c.gain;
    if (maps.predicted) instrument(best, child, conventional, &d);
    history_.push_back(position);
    rotations_without_gain_ = 0;
    route_.clear();
    executed_child_ = child;  // its subtree is kept, re-checked at the next decision
    return d;
  };
  // What decides whether the best branch is worth flying (stop_gain): its own value, or the
  // best the conventional count reaches on this tree (without a predicted map the gain set is
  // conventional and the two coincide).
  const double stop_value = config_.stop_gain == StopGain::kConventional && maps.predicted
                                ? conventional.second
                                : best_value;
  // Near the goal of the route that ended last, the frontier it was planned for is worth a
  // crumb (crumb_near_goal_m).
  const bool near_ended_goal = config_.crumb_near_goal_m > 0 && route_.empty() && ended_goal_ &&
                               (position - *ended_goal_).norm() <= config_.crumb_near_goal_m;
  const double worth = near_ended_goal ? config_.crumbValue() : config_.min_value;
  if (best >= 0 && stop_value >= worth) return takeBranch();
  // Nothing worth flying. A straight leg to `target`, heading along it (backtracks, routes).
  auto flyTo = [&](const Vec3d& target, PlannerDecision::Kind kind) {
    d.kind = kind;
    const Vec3d delta = target - position;
    const double heading = delta.head<2>().norm() > 1e-3 ? std::atan2(delta.y(), delta.x()) : yaw;
    d.segment = TrajectorySegment(position, yaw, target, heading, config_.limits);
    rotations_without_gain_ = 0;
    keepSubtree(-1, target, d.segment.endYaw(), maps);
  };
  // On a frontier route: its next leg, if still traversable.
  if (!route_.empty()) {
    const Vec3d next = route_.front();
    if (pointKnownFree(*maps.traversability, next, position, config_.traversability) &&
        traversableFraction(*maps.traversability, position, next, position,
                            config_.traversability) >= 1.0) {
      route_.erase(route_.begin());
      // Its goal counts as reached once the last leg is flown: a route the tree interrupts (it
      // found something worth flying on the way) leaves its frontier open for later.
      if (route_.empty()) {
        reached_goals_.push_back(next);
        ended_goal_ = next;
      }
      history_.push_back(position);
      flyTo(next, PlannerDecision::Kind::kRoute);
      return d;
    }
    dropRoute(route_.back());  // blocked by what was measured since: plan afresh
    ended_goal_ = route_.back();
    route_.clear();
  }
  // Turn in place a quarter, turns_before_route times (four: a full turn); then route to a
  // frontier (if enabled) or go back one viewpoint.
  if (rotations_without_gain_ < config_.turns_before_route) {
    ++rotations_without_gain_;
    d.kind = PlannerDecision::Kind::kRotate;
    d.segment = TrajectorySegment(position, yaw, position, yaw + M_PI / 2, config_.limits);
    // Sampling globally, the tree grows over these decisions: it is kept whole (re-rooted at the
    // turned yaw, re-checked and re-valued); sampling locally, it starts afresh.
    keepSubtree(config_.global_sampling ? 0 : -1, position, d.segment.endYaw(), maps);
    return d;
  }
  if (config_.frontier_routing) {
    auto route = [&](const std::vector<Vec3d>& excluded) {
      return routeToFrontier(*maps.traversability, position, maps.measured->layer().boundsM(),
                             config_.min_height_m, config_.max_height_m, config_.traversability,
                             config_.frontier_route, excluded);
    };
    std::vector<Vec3d> excluded = reached_goals_;
    excluded.insert(excluded.end(), abandoned_goals_.begin(), abandoned_goals_.end());
    auto r = route(excluded);
    if ((!r || r->waypoints.empty()) && !abandoned_goals_.empty()) {
      // No frontier left but goals given up (retry_abandoned): all of them again, afresh.
      abandoned_goals_.clear();
      dropped_goals_.clear();
      r = route(reached_goals_);
    }
    const bool flyable =
        r && !r->waypoints.empty() &&
        pointKnownFree(*maps.traversability, r->waypoints.front(), position,
                       config_.traversability) &&
        traversableFraction(*maps.traversability, position, r->waypoints.front(), position,
                            config_.traversability) >= 1.0;
    if (r && !r->waypoints.empty() && !flyable) dropRoute(r->waypoints.back());
    if (flyable) {
      route_.assign(r->waypoints.begin() + 1, r->waypoints.end());
      ended_goal_.reset();
      if (route_.empty()) {
        reached_goals_.push_back(r->waypoints.back());
        ended_goal_ = r->waypoints.back();
      }
      d.route_length_m = r->length_m;
      d.route_cells_checked = r->cells_checked;
      history_.push_back(position);
      flyTo(r->waypoints.front(), PlannerDecision::Kind::kRoute);
      return d;
    }
  }
  // No route: a crumb still worth crumb_value before going back.
  if (best >= 0 && stop_value >= config_.crumbValue()) return takeBranch();
  // Back along the flown path. The line to the last history point is the reverse of an
  // executed explore segment (the vehicle stands where that segment ended, or where a backtrack
  // to it ended), so it is checked as flown space: no OCCUPIED voxel within the collision
  // radius, UNKNOWN allowed (the body swept it), no safety margin. The full check refused most
  // such legs: the clearing radius that let the segment start no longer covers its far end, and
  // surfaces measured since may sit inside the margin. If that leg is blocked, any line to an
  // earlier point is a shortcut nobody flew: the full check.
  TraversabilityConfig flown = config_.traversability;
  flown.safety_margin_m = 0.0;
  flown.clearing_radius_m = std::numeric_limits<double>::infinity();
  bool retrace = true;
  while (!history_.empty()) {
    const Vec3d back = history_.back();
    history_.pop_back();
    const TraversabilityConfig& check = retrace ? flown : config_.traversability;
    retrace = false;
    if (traversableFraction(*maps.traversability, position, back, position, check) < 1.0) {
      continue;
    }
    flyTo(back, PlannerDecision::Kind::kBacktrack);
    return d;
  }
  d.kind = PlannerDecision::Kind::kDone;
  d.segment = TrajectorySegment(position, yaw, position, yaw, config_.limits);
  return d;
}

void InformativePlanner::dropRoute(const Vec3d& goal) {
  const int after = config_.frontier_route.abandon_after_drops;
  if (after <= 0) return;
  auto it = std::find_if(dropped_goals_.begin(), dropped_goals_.end(), [&](const auto& g) {
    return (g.first - goal).norm() < config_.frontier_route.reached_radius_m;
  });
  if (it == dropped_goals_.end()) it = dropped_goals_.insert(dropped_goals_.end(), {goal, 0});
  if (++it->second == after) {
    (config_.frontier_route.retry_abandoned ? abandoned_goals_ : reached_goals_).push_back(goal);
  }
}

}  // namespace foresight
