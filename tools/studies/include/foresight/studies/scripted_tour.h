#pragma once
/// A fixed, deterministic flight through every room of a scene, for studies without a planner
/// (the fusion study): rest-to-rest minimum-jerk moves between waypoints, turns in place to face
/// the next move, and a full turn at every room centre.
#include <string>
#include <vector>

#include "foresight/planning/trajectory_segment.h"
#include "foresight/scenes/ground_truth.h"
#include "foresight/scenes/scene.h"
#include "foresight/sim/se3_controller.h"

namespace foresight {

struct ScriptedTourConfig {
  double height_m = 1.3;
  double speed_m_s = 0.8;          ///< peak speed of a move
  double acceleration_m_s2 = 3.0;  ///< peak acceleration of a move
  double yaw_rate_rad_s = 0.8;     ///< peak yaw rate of a turn
  double door_approach_m = 0.6;    ///< waypoints this far either side of a door's centre
  /// Every straight move keeps at least this distance from occupied ground-truth voxels; rooms
  /// that cannot be reached that way are skipped (and listed).
  double clearance_m = 0.25;
  /// Heights of further full turns at every room centre, after the one at `height_m` (the
  /// camera has no gimbal: from one height it misses the floor and ceiling near the walls).
  /// A height whose vertical move is not clear of occupied voxels is left out for that room.
  std::vector<double> extra_turn_heights_m;

  void validate(const std::string& prefix) const;
};

/// One primitive, starting at `t0`: a straight move at fixed yaw, or a turn in place.
struct TourSegment {
  double t0 = 0;
  TrajectorySegment motion;
};

class ScriptedTour {
 public:
  /// Depth-first through the room graph from the start room: centre, full turn, then each
  /// unvisited neighbour through its door and back.
  ScriptedTour(const Scene& scene, const GroundTruth& gt, const ScriptedTourConfig& config);

  double duration() const {
    return segments_.empty() ? 0.0 : segments_.back().t0 + segments_.back().motion.duration();
  }
  /// The reference at `t` (held at the last point after the end).
  TrajectoryPoint at(double t) const;
  const std::vector<TourSegment>& segments() const { return segments_; }
  const std::vector<std::string>& visitedRooms() const { return visited_; }
  const std::vector<std::string>& skippedRooms() const { return skipped_; }
  double pathLengthM() const;

 private:
  void moveTo(const Vec3d& p);
  void turnTo(double yaw);
  void push(const Vec3d& to, double yaw_to);

  ScriptedTourConfig config_;
  std::vector<TourSegment> segments_;
  Vec3d position_;
  double yaw_;
  std::vector<std::string> visited_, skipped_;
};

}  // namespace foresight
