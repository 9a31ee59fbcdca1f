#pragma once
/// The RRT*-inspired informative planner (Schmid et al. 2020; DESIGN.md §8, thesis §3.5): a tree
/// of rest-to-rest trajectory segments rooted at the vehicle, grown by a fixed number of
/// expansions per decision, valued by gain per time along each branch; the root's child on the
/// best branch is executed, the rest of its subtree kept and re-checked at the next decision.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "foresight/common/random.h"
#include "foresight/planning/frontier_route.h"
#include "foresight/planning/gain.h"
#include "foresight/planning/trajectory_segment.h"
#include "foresight/planning/traversability.h"

namespace foresight {

/// planner.stop_gain: the value that decides whether a branch is worth flying.
enum class StopGain { kOwn, kConventional };
inline constexpr EnumNameTable<StopGain, 2> kStopGainNames = {
    {{StopGain::kOwn, "own"}, {StopGain::kConventional, "conventional"}}};

struct PlannerConfig {
  int expansions_per_decision = 30;
  double max_extension_m = 5.0;   ///< longest segment; also the half-size of the sampling box
  double min_extension_m = 0.4;   ///< shorter (after cropping) segments are dropped
  double density_radius_m = 0.5;  ///< no two viewpoints closer than this
  double near_radius_m = 2.0;     ///< best-parent and rewiring neighbourhood
  double crop_margin_m = 0.2;     ///< a cropped segment ends this far before the blocked point
  int yaw_samples = 16;           ///< candidate yaws per viewpoint
  double min_height_m = 0.5;
  double max_height_m = 2.0;
  /// Below this value (gain per second) the best branch is not worth flying: turn, then route
  /// to a frontier (frontier_routing) or backtrack. 25: config/experiments/stall_tuning.yaml
  /// (session 17, conventional planner, calibration scenes large_flat 101-103, 900 s): mean
  /// coverage AUC 0.761 against 0.717 for the earlier 1 (0.726 for 100, 0.717 for 400), longest
  /// stall below 90 % 70 s against 240 s; 100 and 400 stalled 430-610 s on one scene each.
  /// 300 (with crumb_value 25, crumb_near_goal_m 3 and frontier_route.shift_cells) since
  /// session 23: config/experiments/route_shift.yaml, 9 calibration runs, mean AUC 0.8103
  /// against 0.7672 for 25 alone, higher on every run, longest stall below 90 % 30 s against
  /// 70 s, no collision (results/route_shift/). Tuned in the thesis regime only.
  double min_value = 300.0;
  /// Quarter turns in place, with nothing worth min_value, before a frontier route or a
  /// backtrack is taken; after every route that arrives where the tree finds nothing too. 4 (a
  /// full turn: the camera has no gimbal) is the behaviour before this key. At stop value 25 on
  /// the calibration scenes the turns took 94 s of the 517 s until 90 % coverage
  /// (results/stall_tuning/README.md). Fewer (0, 1, 2) gave +2.9 to +3.9 % mean AUC there
  /// (results/turn_tuning/, session 18), not kept by that file's declared rule: 0, the best,
  /// stalled 90 s against 70 s. On 9 calibration runs (results/turn_followup/) 1 gave mean AUC
  /// 0.754 against 4's 0.728 with a longest stall of 70 s against 80 s, and stayed the choice
  /// when checked with the route give-up (results/turn_abandon_check/): the default since
  /// session 21. 0: route (or backtrack) at once; global_sampling then never runs (it samples
  /// during the turns).
  int turns_before_route = 1;
  /// With nothing worth min_value after the turns and no frontier route to take, a branch
  /// worth at least this (a crumb of unknown space) is flown before backtracking; < 0: none
  /// below min_value (the behaviour before this key). With a raised min_value the planner
  /// otherwise turns and backtracks in place while small gains are all that is left
  /// (large_flat 102, min_value 100: no gain for 610 s; config/experiments/stall_tuning.yaml).
  /// 25 since session 23 (with min_value 300; results/route_shift/); -1 before.
  double crumb_value = 25.0;
  double crumbValue() const { return crumb_value < 0 ? min_value : crumb_value; }
  /// Within this distance (m) of the goal of the frontier route that ended last (its last leg
  /// flown, or the route given up on the way), a branch worth crumb_value is flown, not only one
  /// worth min_value: the frontier the route was planned for is explored although the local
  /// tree values it below min_value there (the tree samples known free space only, so the
  /// unknown room beyond a doorway adds little until the vehicle is in it). 0: off (the
  /// behaviour before this key); with no crumb_value it changes nothing. Found in
  /// results/route_switch_legs/ (large_flat 102 seed 3, min_value 300, crumb 25): a route to
  /// the doorway of two unseen rooms (5885 unknown voxels in sight) ended 0.5 m short, the
  /// tree's best there was worth 123, and the vehicle turned and routed on to frontier cells
  /// seeing 19-60 voxels for the remaining 450 s (0.897 to 0.899; the default reached 0.97).
  /// That run's stall was a doorway no route could pass (frontier_route.shift_cells); with both,
  /// 3 is the default since session 23 (results/route_shift/; results/route_goal_crumb/ without
  /// shifted cells: +3.7 % mean AUC, the 450 s stall unchanged, not adopted).
  double crumb_near_goal_m = 3.0;
  /// Which value min_value and crumb_value are compared with. `own`: the best branch's value
  /// by the gain set (the behaviour before this key). `conventional`: the best value the
  /// conventional count (voxels the measured map does not know, per second) reaches on the same
  /// tree, the same scale for every gain set; the branch flown is still the gain set's best.
  /// The thesis gain discounts predicted space (beta 0.225): at a stop value tuned on the
  /// conventional gain it can stop exploring while measurable space is in reach
  /// (results/headline_stop25/: large_flat 2 seed 4, no explore decision after 200 s). Without
  /// a predicted map the two coincide.
  StopGain stop_gain = StopGain::kOwn;
  int max_tree_nodes = 400;
  /// When the local tree has nothing worth flying, the decisions that turn in place before a
  /// backtrack sample over the whole explored volume (the measured map's extent) instead of
  /// ±max_extension_m around the vehicle, and keep their tree from one to the next (the thesis
  /// configuration's switch from semi-local to global sampling, DESIGN.md §8), so that a large
  /// home is not abandoned with unexplored rooms beyond the local box. Off by default: measured
  /// on large_flat 101 (thesis regime, seed 1, 900 s) it explored less than turning and
  /// backtracking alone (final coverage 0.317 vs 0.530): its tree, 400 nodes at most, fills the
  /// rooms already seen and rarely threads a 0.9 m doorway, the history is spent on backtracks
  /// that end where it started, and the vehicle stays "done" from ~500 s on. A route to a
  /// distant frontier through known free space is the next thing to measure.
  bool global_sampling = false;
  /// Expansions of each such decision (the tree may grow across the house).
  int global_expansions_per_decision = 120;
  /// When the local tree has nothing worth flying and the turns in place found nothing either,
  /// fly a route through known free space to the most valuable reachable frontier cluster
  /// (frontier_route.h) before falling back to backtracking; the route is flown leg by leg while
  /// the tree still finds nothing (any branch worth flying takes over).
  bool frontier_routing = true;
  FrontierRouteConfig frontier_route;
  VehicleLimits limits;
  TraversabilityConfig traversability;
  GainConfig gain;

  void validate(const std::string& prefix) const;
};

/// What one decision chose and why.
struct PlannerDecision {
  enum class Kind { kExplore, kRotate, kBacktrack, kRoute, kDone } kind = Kind::kDone;
  TrajectorySegment segment;
  double value = 0;  ///< gain per second of the chosen branch
  GainTerms gain;    ///< of the executed segment's viewpoint
  int tree_nodes = 0;
  int expansions_added = 0;
  /// kRoute decisions that planned a new route: its length and the traversability checks made.
  double route_length_m = 0;
  int route_cells_checked = 0;
  /// Instrumentation of explore decisions made with a predicted map (DESIGN.md §8; NaN / kNone
  /// otherwise). The share of the chosen branch's gain that comes from the scene-completion
  /// terms (GainTerms::completionPart).
  double completion_share = std::numeric_limits<double>::quiet_NaN();
  /// What the conventional gain (measured UNKNOWN, rays stopped by the measured map, its own
  /// best yaw per viewpoint) would choose on the same tree with the same segment times: the
  /// same branch; another branch that starts with the same (executed) segment; another first
  /// segment; or nothing worth flying (below min_value).
  enum class Counterfactual { kNone, kSame, kOtherBranchSameStart, kOther, kWouldNotFly }
      conventional = Counterfactual::kNone;
};
std::string counterfactualName(PlannerDecision::Counterfactual c);
std::string decisionKindName(PlannerDecision::Kind k);

class InformativePlanner {
 public:
  InformativePlanner(const PlannerConfig& config, const CameraIntrinsics& intrinsics,
                     uint64_t seed);

  /// Plans from the vehicle at rest at (position, yaw) on the current maps.
  PlannerDecision plan(const Vec3d& position, double yaw, const PlanningMaps& maps);

  const PlannerConfig& config() const { return config_; }

 private:
  struct Node {
    Vec3d position;
    double yaw = 0;
    int parent = -1;
    TrajectorySegment segment;  ///< from the parent
    GainTerms gain;
    double gain_total = 0;
    double conventional_gain = 0;  ///< the conventional count at its own best yaw
    double branch_gain = 0, branch_time = 0;  ///< sums from the root
    bool alive = true;
  };

  void evaluate(Node* node, const PlanningMaps& maps) const;
  void updateBranch(int index);
  bool connect(int parent, const Vec3d& p, double yaw, const PlanningMaps& maps,
               const Vec3d& current, TrajectorySegment* out) const;
  /// One RRT* expansion towards a target drawn within ±max_extension_m of the root, or in
  /// `global_box` (x and y) when given; z within the height limits.
  bool expand(const PlanningMaps& maps, const Vec3d& current, const Aabb* global_box);
  void keepSubtree(int child, const Vec3d& position, double yaw, const PlanningMaps& maps);
  /// The branch the conventional count values most on the current tree, and its value per
  /// second (-1, -1 without one); nodes hold the count only where a predicted map exists.
  std::pair<int, double> conventionalBest() const;
  /// Fills the decision's instrumentation for the chosen node `best` (explore decisions).
  /// `conventional`: conventionalBest() on the same tree.
  void instrument(int best, int child, std::pair<int, double> conventional,
                  PlannerDecision* d) const;

  PlannerConfig config_;
  CameraIntrinsics intrinsics_;
  Rng rng_;
  std::vector<Node> nodes_;  ///< nodes_[0] is the root
  /// Start points of the executed explore segments: with the current position, the flown
  /// path, which backtracking retraces leg by leg.
  std::vector<Vec3d> history_;
  int rotations_without_gain_ = 0;
  std::vector<Vec3d> route_;          ///< remaining waypoints of the frontier route
  std::vector<Vec3d> reached_goals_;  ///< goals of routes planned so far
  /// The goal of the route that ended last (flown or given up), while no other is in flight.
  std::optional<Vec3d> ended_goal_;
  /// Goals of routes given up, with how often (frontier_route.abandon_after_drops).
  std::vector<std::pair<Vec3d, int>> dropped_goals_;
  /// Goals given up abandon_after_drops times and set aside (frontier_route.retry_abandoned).
  std::vector<Vec3d> abandoned_goals_;
  /// Counts a route to `goal` given up; at abandon_after_drops the goal counts as reached.
  void dropRoute(const Vec3d& goal);
  int executed_child_ = -1;  ///< the root's child executed last, until the next decision
};

}  // namespace foresight
