#pragma once
/// Traversability of points and segments in a map view (DESIGN.md §6): the collision radius plus
/// the safety margin, the same for every approach.
#include <string>

#include "foresight/mapping/map_views.h"

namespace foresight {

struct TraversabilityConfig {
  double vehicle_radius_m = 0.1;  ///< the collision radius (the same for every approach)
  double safety_margin_m = 0.15;  ///< added to the radius: 0.25 m checked by default
  /// Within this distance of the current position UNKNOWN counts as FREE, so the vehicle can
  /// start and turn in place before it has seen its surroundings.
  double clearing_radius_m = 1.0;
  /// At the vehicle's own position the check radius is the vehicle radius less this. The map
  /// marks a band up to one voxel in front of each surface OCCUPIED and tests voxel cubes, so a
  /// vehicle standing clear of every surface can find an OCCUPIED cube inside its own radius (a
  /// surface measured after it arrived); with 0 (the default) no segment, route or backtrack
  /// can then leave and the planner decides `done` to the end. The radius still grows one for
  /// one with the distance from the vehicle, so only legs that move away from such a cube pass.
  double start_tolerance_m = 0.0;

  double checkRadiusM() const { return vehicle_radius_m + safety_margin_m; }
  void validate(const std::string& prefix) const;
};

/// True if every voxel whose cube comes within the check radius of `p_W` (a full sphere, not a
/// shell) is FREE in `view` — or UNKNOWN within the clearing radius of `current_W`. The check
/// radius is min(vehicle radius + safety margin, vehicle radius − start tolerance +
/// |p_W − current_W|): the full margin everywhere except near the vehicle, so that a vehicle
/// later found inside its margin can move away (never nearer than its radius less the start
/// tolerance, 0 by default).
bool pointTraversable(const MapView& view, const Vec3d& p_W, const Vec3d& current_W,
                      const TraversabilityConfig& config);

/// pointTraversable without the clearing radius: the whole checked sphere is FREE in `view`.
/// Every segment the planner flies ends in such a point (DESIGN.md §6): unknown space beside
/// the vehicle may be crossed on the way out of an unseen spot, never chosen as a destination.
bool pointKnownFree(const MapView& view, const Vec3d& p_W, const Vec3d& current_W,
                    const TraversabilityConfig& config);

/// Checks points every half voxel along the segment a → b. Returns the fraction of the segment
/// (0..1) that is traversable from a before the first blocked point (1 = all of it).
double traversableFraction(const MapView& view, const Vec3d& a_W, const Vec3d& b_W,
                           const Vec3d& current_W, const TraversabilityConfig& config);

}  // namespace foresight
