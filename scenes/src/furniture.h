#pragma once
// Parametric furniture for the house generator (private to scenes/).
//
// Every piece is built in a local frame: footprint [0, w] x [0, d], front at y = 0, back at
// y = d (the side that goes against a wall), z up from the floor.
#include <string>
#include <vector>

#include "foresight/common/random.h"
#include "foresight/scenes/scene.h"

namespace foresight::internal {

struct Part {
  Aabb box;               ///< local frame
  bool cylinder = false;  ///< a vertical cylinder inscribed in `box`
};

/// A horizontal surface small objects can stand on (local frame).
struct Surface {
  double x0, y0, x1, y1, z;
  double max_height;  ///< free height above it
};

struct Furniture {
  std::string kind;
  SemanticClass semantic_class = SemanticClass::kFurniture;
  double w = 0, d = 0, h = 0;
  std::vector<Part> parts;
  std::vector<Surface> surfaces;
};

Furniture makeSofa(Rng& rng, bool armchair);
Furniture makeTable(Rng& rng, double w, double d, double h);
Furniture makeChair(Rng& rng);
Furniture makeBed(Rng& rng);
Furniture makeCabinet(Rng& rng, const std::string& kind, double w, double d, double h);
Furniture makeShelf(Rng& rng);
Furniture makeTvUnit(Rng& rng);
Furniture makeTv(double w);
Furniture makeFridge(Rng& rng);
Furniture makeBathtub(Rng& rng);
Furniture makeToilet(Rng& rng);
Furniture makeLamp(Rng& rng);
Furniture makePlant(Rng& rng);
/// A small object (box, cylinder or stack) fitting in `max_w` x `max_d` x `max_h`.
Furniture makeSmallObject(Rng& rng, double max_w, double max_d, double max_h);

/// Placement of a local frame in the world: a 90° multiple about z and a translation, so that
/// local axis-aligned boxes stay axis-aligned.
struct Placement {
  int quarter_turns = 0;  ///< 0: back to +y (north wall); 1: back to -x; 2: back to -y; 3: back to +x
  double x = 0, y = 0;    ///< world min corner of the footprint
  double z = 0;           ///< floor (or support) height
  double w = 0, d = 0;    ///< local footprint size

  Aabb toWorld(const Aabb& local) const;
  /// World footprint as an Aabb with the given z range.
  Aabb footprint(double z0, double z1) const;
};

/// Triangle mesh of `f` placed by `p`.
TriangleMesh buildMesh(const Furniture& f, const Placement& p);

}  // namespace foresight::internal
