#include "furniture.h"

#include <algorithm>

#include "foresight/scenes/primitives.h"

namespace foresight::internal {
namespace {

Aabb box(double x0, double y0, double z0, double x1, double y1, double z1) {
  Aabb b;
  b.min = Vec3d(x0, y0, z0);
  b.max = Vec3d(x1, y1, z1);
  return b;
}

void addLegs(Furniture& f, double w, double d, double z_top, double leg, double inset) {
  const double xs[2] = {inset, w - inset - leg};
  const double ys[2] = {inset, d - inset - leg};
  for (double x : xs) {
    for (double y : ys) f.parts.push_back({box(x, y, 0, x + leg, y + leg, z_top), false});
  }
}

}  // namespace

Furniture makeSofa(Rng& rng, bool armchair) {
  Furniture f;
  f.kind = armchair ? "armchair" : "sofa";
  f.semantic_class = armchair ? SemanticClass::kChair : SemanticClass::kSofa;
  f.w = armchair ? rng.uniform(0.8, 1.0) : rng.uniform(1.6, 2.4);
  f.d = rng.uniform(0.8, 0.95);
  f.h = rng.uniform(0.8, 0.95);
  const double seat = rng.uniform(0.4, 0.46), arm = rng.uniform(0.15, 0.22);
  const double arm_h = seat + rng.uniform(0.15, 0.25), back = rng.uniform(0.18, 0.25);
  f.parts.push_back({box(arm, 0, 0, f.w - arm, f.d - back, seat), false});
  f.parts.push_back({box(0, f.d - back, 0, f.w, f.d, f.h), false});
  f.parts.push_back({box(0, 0, 0, arm, f.d - back, arm_h), false});
  f.parts.push_back({box(f.w - arm, 0, 0, f.w, f.d - back, arm_h), false});
  return f;
}

Furniture makeTable(Rng& rng, double w, double d, double h) {
  Furniture f;
  f.kind = "table";
  f.semantic_class = SemanticClass::kTable;
  f.w = w;
  f.d = d;
  f.h = h;
  const double top = rng.uniform(0.03, 0.05), leg = rng.uniform(0.04, 0.07);
  f.parts.push_back({box(0, 0, h - top, w, d, h), false});
  addLegs(f, w, d, h - top, leg, 0.04);
  f.surfaces.push_back({0.05, 0.05, w - 0.05, d - 0.05, h, 0.4});
  return f;
}

Furniture makeChair(Rng& rng) {
  Furniture f;
  f.kind = "chair";
  f.semantic_class = SemanticClass::kChair;
  f.w = rng.uniform(0.42, 0.5);
  f.d = rng.uniform(0.44, 0.52);
  f.h = rng.uniform(0.85, 0.98);
  const double seat = rng.uniform(0.43, 0.47), leg = 0.04, back = 0.05;
  f.parts.push_back({box(0, 0, seat - 0.05, f.w, f.d, seat), false});
  f.parts.push_back({box(0, f.d - back, seat, f.w, f.d, f.h), false});
  addLegs(f, f.w, f.d, seat - 0.05, leg, 0.01);
  return f;
}

Furniture makeBed(Rng& rng) {
  Furniture f;
  f.kind = "bed";
  f.semantic_class = SemanticClass::kBed;
  f.w = rng.bernoulli(0.5) ? rng.uniform(0.9, 1.2) : rng.uniform(1.4, 1.8);
  f.d = rng.uniform(1.95, 2.15);
  f.h = rng.uniform(0.8, 1.0);  // headboard; low enough to count as a low item
  const double frame = rng.uniform(0.25, 0.35), mattress = frame + rng.uniform(0.18, 0.25);
  const double head = 0.08;
  f.parts.push_back({box(0, 0, 0, f.w, f.d - head, frame), false});
  f.parts.push_back({box(0.03, 0.03, frame, f.w - 0.03, f.d - head, mattress), false});
  f.parts.push_back({box(0, f.d - head, 0, f.w, f.d, f.h), false});
  return f;
}

Furniture makeCabinet(Rng& rng, const std::string& kind, double w, double d, double h) {
  Furniture f;
  f.kind = kind;
  f.semantic_class = SemanticClass::kFurniture;
  f.w = w;
  f.d = d;
  f.h = h;
  const double plinth = rng.uniform(0.0, 0.08);
  f.parts.push_back({box(0.02, 0.02, 0, w - 0.02, d - 0.02, plinth + 0.01), false});
  f.parts.push_back({box(0, 0, plinth, w, d, h), false});
  if (h < 1.3) f.surfaces.push_back({0.04, 0.04, w - 0.04, d - 0.04, h, 0.45});
  return f;
}

Furniture makeShelf(Rng& rng) {
  Furniture f;
  f.kind = "shelf";
  f.semantic_class = SemanticClass::kFurniture;
  f.w = rng.uniform(0.8, 1.2);
  f.d = rng.uniform(0.3, 0.4);
  f.h = rng.uniform(1.6, 2.0);
  const double side = 0.025, board = 0.025, back = 0.015;
  f.parts.push_back({box(0, 0, 0, side, f.d, f.h), false});
  f.parts.push_back({box(f.w - side, 0, 0, f.w, f.d, f.h), false});
  f.parts.push_back({box(side, f.d - back, 0, f.w - side, f.d, f.h), false});
  const int boards = int(rng.uniformInt(3, 5));
  const double pitch = (f.h - board) / boards;
  for (int i = 0; i <= boards; ++i) {
    const double z0 = i * pitch;
    f.parts.push_back({box(side, 0, z0, f.w - side, f.d - back, z0 + board), false});
    if (i < boards) {
      f.surfaces.push_back({side + 0.02, 0.03, f.w - side - 0.02, f.d - back - 0.02, z0 + board,
                            pitch - board - 0.03});
    }
  }
  return f;
}

Furniture makeTvUnit(Rng& rng) {
  Furniture f = makeCabinet(rng, "tv_unit", rng.uniform(1.3, 1.8), rng.uniform(0.38, 0.45),
                            rng.uniform(0.42, 0.55));
  f.surfaces.clear();  // its top holds the TV, which the generator places itself
  return f;
}

Furniture makeTv(double w) {
  Furniture f;
  f.kind = "tv";
  f.semantic_class = SemanticClass::kTvs;
  f.w = w;
  f.d = 0.25;
  f.h = 0.56 * w + 0.08;
  f.parts.push_back({box(0.3 * w, 0.02, 0, 0.7 * w, 0.23, 0.02), false});  // foot
  f.parts.push_back({box(0.46 * w, 0.14, 0.02, 0.54 * w, 0.18, 0.08), false});  // neck
  f.parts.push_back({box(0, 0.13, 0.08, w, 0.19, f.h), false});          // panel
  return f;
}

Furniture makeFridge(Rng& rng) {
  return makeCabinet(rng, "fridge", rng.uniform(0.6, 0.75), rng.uniform(0.6, 0.7),
                     rng.uniform(1.7, 1.95));
}

Furniture makeBathtub(Rng& rng) {
  Furniture f;
  f.kind = "bathtub";
  f.semantic_class = SemanticClass::kFurniture;
  f.w = rng.uniform(1.5, 1.75);
  f.d = rng.uniform(0.7, 0.8);
  f.h = rng.uniform(0.5, 0.6);
  const double rim = 0.08;
  f.parts.push_back({box(0, 0, 0, f.w, f.d, 0.12), false});
  f.parts.push_back({box(0, 0, 0, rim, f.d, f.h), false});
  f.parts.push_back({box(f.w - rim, 0, 0, f.w, f.d, f.h), false});
  f.parts.push_back({box(rim, 0, 0, f.w - rim, rim, f.h), false});
  f.parts.push_back({box(rim, f.d - rim, 0, f.w - rim, f.d, f.h), false});
  return f;
}

Furniture makeToilet(Rng& rng) {
  Furniture f;
  f.kind = "toilet";
  f.semantic_class = SemanticClass::kObjects;
  f.w = rng.uniform(0.36, 0.42);
  f.d = rng.uniform(0.6, 0.7);
  f.h = rng.uniform(0.75, 0.85);
  f.parts.push_back({box(0.05, 0.0, 0, f.w - 0.05, f.d - 0.2, 0.42), true});
  f.parts.push_back({box(0, f.d - 0.2, 0, f.w, f.d, f.h), false});
  return f;
}

Furniture makeLamp(Rng& rng) {
  Furniture f;
  f.kind = "lamp";
  f.semantic_class = SemanticClass::kObjects;
  const double r = rng.uniform(0.15, 0.22);
  f.w = f.d = 2 * r;
  f.h = rng.uniform(1.4, 1.8);
  f.parts.push_back({box(0, 0, 0, f.w, f.d, 0.03), true});
  f.parts.push_back({box(r - 0.015, r - 0.015, 0.03, r + 0.015, r + 0.015, f.h - 0.25), true});
  f.parts.push_back({box(0, 0, f.h - 0.25, f.w, f.d, f.h), true});
  return f;
}

Furniture makePlant(Rng& rng) {
  Furniture f;
  f.kind = "plant";
  f.semantic_class = SemanticClass::kObjects;
  const double r = rng.uniform(0.15, 0.25);
  f.w = f.d = 2 * r;
  const double pot = rng.uniform(0.25, 0.4);
  f.h = pot + rng.uniform(0.4, 0.9);
  f.parts.push_back({box(0.15 * r, 0.15 * r, 0, 1.85 * r, 1.85 * r, pot), true});
  f.parts.push_back({box(0, 0, pot, f.w, f.d, f.h), true});
  return f;
}

Furniture makeSmallObject(Rng& rng, double max_w, double max_d, double max_h) {
  Furniture f;
  f.semantic_class = SemanticClass::kObjects;
  const double s = std::min({max_w, max_d, 0.35});
  const int kind = int(rng.uniformInt(0, 2));
  if (kind == 0) {  // vase, cup, bottle
    f.kind = "vase";
    f.w = f.d = rng.uniform(0.06, std::max(0.07, s));
    f.h = rng.uniform(0.08, std::max(0.09, std::min(max_h, 0.4)));
    f.parts.push_back({box(0, 0, 0, f.w, f.d, f.h), true});
  } else if (kind == 1) {  // box, book pile
    f.kind = "box";
    f.w = rng.uniform(0.08, std::max(0.09, std::min(max_w, 0.4)));
    f.d = rng.uniform(0.08, std::max(0.09, std::min(max_d, 0.35)));
    f.h = rng.uniform(0.04, std::max(0.05, std::min(max_h, 0.3)));
    f.parts.push_back({box(0, 0, 0, f.w, f.d, f.h), false});
  } else {  // books standing in a row
    f.kind = "books";
    const int n = int(rng.uniformInt(2, 6));
    f.d = rng.uniform(0.12, std::max(0.13, std::min(max_d, 0.25)));
    f.h = rng.uniform(0.15, std::max(0.16, std::min(max_h, 0.3)));
    double x = 0;
    for (int i = 0; i < n; ++i) {
      const double t = rng.uniform(0.02, 0.05);
      const double hi = f.h * rng.uniform(0.8, 1.0);
      f.parts.push_back({box(x, 0, 0, x + t, f.d, hi), false});
      x += t + 0.002;
    }
    f.w = x;
  }
  return f;
}

Aabb Placement::toWorld(const Aabb& local) const {
  Aabb out;
  for (int corner = 0; corner < 4; ++corner) {
    const double lx = (corner & 1) ? local.max.x() : local.min.x();
    const double ly = (corner & 2) ? local.max.y() : local.min.y();
    double wx = 0, wy = 0;
    switch (quarter_turns & 3) {
      case 0: wx = lx; wy = ly; break;
      case 1: wx = d - ly; wy = lx; break;
      case 2: wx = w - lx; wy = d - ly; break;
      case 3: wx = ly; wy = w - lx; break;
    }
    out.extend(Vec3d(x + wx, y + wy, z + local.min.z()));
    out.extend(Vec3d(x + wx, y + wy, z + local.max.z()));
  }
  return out;
}

Aabb Placement::footprint(double z0, double z1) const {
  const bool swapped = quarter_turns & 1;
  Aabb b;
  b.min = Vec3d(x, y, z0);
  b.max = Vec3d(x + (swapped ? d : w), y + (swapped ? w : d), z1);
  return b;
}

TriangleMesh buildMesh(const Furniture& f, const Placement& p) {
  TriangleMesh mesh;
  for (const auto& part : f.parts) {
    const Aabb b = p.toWorld(part.box);
    if (part.cylinder) {
      const Vec3d c = b.center();
      const double r = 0.5 * std::min(b.size().x(), b.size().y());
      mesh.append(makeCylinder(Vec3d(c.x(), c.y(), b.min.z()), r, b.size().z(), 16));
    } else {
      mesh.append(makeBox(b));
    }
  }
  return mesh;
}

}  // namespace foresight::internal
