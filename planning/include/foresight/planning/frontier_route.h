#pragma once
/// A route through known free space to a distant frontier (DESIGN.md §8, issue: no stalls): when
/// the semi-local tree finds nothing worth flying, a shortest path over a coarse grid of
/// traversable cells leads to the most valuable cluster of frontier cells (traversable cells
/// beside unknown space at flight height), so the vehicle leaves an explored room through a
/// doorway the local tree never threads.
#include <optional>
#include <string>
#include <vector>

#include "foresight/common/types.h"
#include "foresight/planning/traversability.h"

namespace foresight {

struct FrontierRouteConfig {
  double cell_m = 0.24;          ///< coarse grid (3 map voxels)
  int min_cluster_cells = 4;     ///< smaller frontier clusters are ignored (noise, slits)
  double min_distance_m = 1.0;   ///< clusters nearer than this along the route are ignored
  double max_route_m = 150.0;    ///< search radius along the route
  /// A cluster within this distance of a goal already reached (a route flown to its end) is
  /// not chosen again.
  double reached_radius_m = 1.0;
  /// A goal whose route has been given up this many times (a leg failed its check when due:
  /// the next leg of a route in flight, or the first leg of a route just planned) counts as
  /// reached, matched within reached_radius_m. 0: never (the behaviour before this key): the
  /// same route can be planned again from where it was given up. In results/stop_gain/
  /// (large_flat 1 seed 10) a vehicle alternated 450 s between two points 0.34 m apart: the
  /// route to one goal, planned from the first point, had its second leg blocked 27 % along by
  /// an occupied voxel inside the safety margin (clear with margin 0) once the vehicle stood at
  /// the second point, and clear again after it turned back at the first — a voxel that flips
  /// with the viewpoint. 1 broke that cycle after five routes (to five goals through the same
  /// leg): coverage 0.883 → 0.937 at 900 s, longest stall 560 → 170 s. (Session 22 found the
  /// same pattern in results/retry_check/ to be a grid step the route never checked, refused
  /// from both ends by voxels occupied all along: validate_legs. Whether that leg's voxel
  /// really flipped was read from the route being planned again, and is not re-run.)
  int abandon_after_drops = 0;
  /// With abandon_after_drops > 0: a goal given up is only set aside. When no frontier is left
  /// but goals set aside, they are all tried again (every count of give-ups starts afresh).
  /// false (the behaviour before this key): a goal given up counts as reached for good. In
  /// results/turn_abandon_check/ (large_flat 103 seed 2, abandon 1) the vehicle had given up
  /// every reachable frontier by 720 s at 0.86 coverage and only turned and backtracked after.
  bool retry_abandoned = false;
  /// Every leg of a route passes the check the vehicle applies before it flies that leg (the
  /// full check from the leg's start, InformativePlanner's), so that no route is planned that
  /// the vehicle must drop on the way. The search checks grid cells, not the steps between them:
  /// a diagonal step between two traversable cell centres can pass within the safety margin of
  /// a voxel that neither centre's sphere reaches, and where no corner could be cut the old
  /// route kept such a step unchecked. With this on, a step whose straight leg fails is taken
  /// out of the grid and the route searched again (lazily, as Lazy PRM does: only the steps of
  /// candidate routes are checked), at most max_route_searches times; and each leg is checked
  /// from its own start (the safety margin's ramp and the clearing radius around where the
  /// vehicle will stand), not from `from`. false (the behaviour before this key): steps the
  /// corners could not be cut over are kept unchecked and legs are checked from `from`. In
  /// results/retry_check/ (large_flat 103 seed 2) such a step — (9.88, 15.16, 1.10) to
  /// (9.64, 14.92, 0.86), 18 % along blocked by occupied voxels that were occupied all along —
  /// was planned, flown to and dropped 37 times in 290 s. On by default since session 22
  /// (config/experiments/legs_check.yaml, calibration scenes, 9 runs: mean AUC 0.7672 against
  /// 0.7539, longest stall below 90 % 70 s against 70 s, no collision; results/legs_check/).
  bool validate_legs = true;
  int max_route_searches = 32;
  /// A grid cell whose centre fails the traversability check is tried at points shifted from
  /// it along x or y by 1/5 and 2/5 of a cell, and the first that passes stands for the cell
  /// (its waypoint, its lines of sight). A doorway lets the vehicle's centre pass only within a
  /// band about its centre line: at the thesis regime's 0.25 m checked radius, 0.9 m doors and
  /// 0.08 m voxels (a frame voxel reaches up to 1.5 voxels into the opening) that band is
  /// +-0.08 m, while the nearest cell centre of the 0.24 m grid can lie 0.12 m off it: where two
  /// rows of cells straddle a door, no route passes it. Found in session 23 (large_flat 102
  /// seed 3, route_goal_crumb: the door from the corridor at x = 20.9 m into two unseen rooms
  /// was free but not traversable at every cell). false: the behaviour before this key. On by
  /// default since session 23, with the planner's stop value 300, crumb 25 and crumb near the
  /// goal 3 m (config/experiments/route_shift.yaml: mean AUC 0.8103 against 0.7672, longest
  /// stall 30 s against 70 s; alone, at stop value 25, it did not pass: 0.7577).
  bool shift_cells = true;
  /// A traversable cell is a frontier if a horizontal line of sight from its centre (8
  /// directions) meets `unknown_run` consecutive UNKNOWN voxels within `sight_m` before any
  /// OCCUPIED one: the camera would see unknown space from there. Lines stopped by a surface do
  /// not count (the unknown inside and behind walls is no frontier), nor do isolated unknown
  /// voxels left among measured free ones.
  double sight_m = 2.0;
  int unknown_run = 3;

  void validate(const std::string& prefix) const;
};

struct FrontierRoute {
  /// Waypoints after `from` (the last is the goal), each leg traversable in the view when
  /// planned: the grid path with its corners cut wherever the straight leg passes the check.
  std::vector<Vec3d> waypoints;
  double length_m = 0;
  int cluster_cells = 0;   ///< frontier cells of the chosen cluster
  int unknown_seen = 0;    ///< distinct UNKNOWN voxels its cells' lines of sight meet
  int cells_checked = 0;   ///< traversability checks made (the search's cost)
  int searches = 0;        ///< grid searches made (more than 1: steps failed their leg check)
};

/// The route from `from_W` to the frontier cluster with the largest unknown_seen / (1 m + route
/// length to its nearest cell)
/// within the view's known extent `extent` and heights [min_z, max_z], or nothing if none is
/// reachable. `reached` are goals of earlier routes.
std::optional<FrontierRoute> routeToFrontier(const MapView& view, const Vec3d& from_W,
                                             const Aabb& extent, double min_z, double max_z,
                                             const TraversabilityConfig& traversability,
                                             const FrontierRouteConfig& config,
                                             const std::vector<Vec3d>& reached);

}  // namespace foresight
