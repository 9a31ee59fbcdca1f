#include "foresight/scenes/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>

#include "foresight/common/check.h"
#include "foresight/scenes/triangle_box.h"

namespace foresight {

void GroundTruthConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".voxel_size_m", voxel_size_m, 0.01, 1.0);
}

namespace {

constexpr int kNeighbours6[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

// Faces are tested against voxel cubes grown and shrunk by this tolerance. Growing gives a
// surface mask no 6-connected path crosses (so the interior fill cannot leak, even through
// faces lying exactly on voxel boundaries, as grid-aligned walls do); shrinking tells which
// voxels the surface really passes through. 10 µm absorbs float rounding of vertex
// coordinates (~1e-6 m at 20 m).
constexpr double kContactToleranceM = 1e-5;

constexpr uint8_t kTouchGrown = 1;   // the surface touches the cube grown by the tolerance
constexpr uint8_t kTouchShrunk = 2;  // the surface enters the cube shrunk by the tolerance

// Marks in `mask` (over `box`) the voxels each triangle of `mesh` touches (bits above).
void rasterizeSurface(const TriangleMesh& mesh, const VoxelBox& box, double v,
                      std::vector<uint8_t>* mask) {
  const Vec3d grown = Vec3d::Constant(0.5 * v + kContactToleranceM);
  const Vec3d shrunk = Vec3d::Constant(0.5 * v - kContactToleranceM);
  for (const auto& t : mesh.triangles) {
    const Vec3d a = mesh.vertices[t[0]].cast<double>();
    const Vec3d b = mesh.vertices[t[1]].cast<double>();
    const Vec3d c = mesh.vertices[t[2]].cast<double>();
    Aabb tb;
    tb.extend(a);
    tb.extend(b);
    tb.extend(c);
    // Voxels whose grown cube can touch the triangle's box.
    Vec3i lo = voxelIndexOf(tb.min, v) - Vec3i::Ones();
    Vec3i hi = voxelIndexOf(tb.max, v) + Vec3i::Ones();
    lo = lo.cwiseMax(box.origin);
    hi = hi.cwiseMin(box.origin + box.dims - Vec3i::Ones());
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Vec3i i(x, y, z);
          uint8_t& m = (*mask)[box.linear(i)];
          if (m & kTouchShrunk) continue;
          const Vec3d center = voxelCenter(i, v);
          if (!(m & kTouchGrown)) {
            if (!triangleBoxOverlap(center, grown, a, b, c)) continue;
            m |= kTouchGrown;
          }
          if (triangleBoxOverlap(center, shrunk, a, b, c)) m |= kTouchShrunk;
        }
      }
    }
  }
}

// Generalised winding number of a closed mesh around p (1 inside, 0 outside), summing the
// signed solid angles of the triangles (Van Oosterom & Strackee 1983).
double windingNumber(const TriangleMesh& mesh, const Vec3d& p) {
  double sum = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3d a = mesh.vertices[t[0]].cast<double>() - p;
    const Vec3d b = mesh.vertices[t[1]].cast<double>() - p;
    const Vec3d c = mesh.vertices[t[2]].cast<double>() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(num, den);
  }
  return sum / (4.0 * M_PI);
}

// Voxels of a closed object: those the surface passes through, those enclosed by it, and those
// the surface only touches on their boundary that lie inside it. The enclosed ones are the
// voxels a 6-connected fill from the padded box boundary cannot reach through the grown mask.
std::vector<uint8_t> solidFromSurface(const TriangleMesh& mesh, const std::vector<uint8_t>& touch,
                                      const VoxelBox& box, double v) {
  std::vector<uint8_t> outside(touch.size(), 0);
  std::deque<int64_t> queue;
  auto seed = [&](const Vec3i& i) {
    const int64_t l = box.linear(i);
    if (!touch[l] && !outside[l]) {
      outside[l] = 1;
      queue.push_back(l);
    }
  };
  const Vec3i d = box.dims;
  for (int z = 0; z < d.z(); ++z) {
    for (int y = 0; y < d.y(); ++y) {
      for (int x = 0; x < d.x(); ++x) {
        if (x == 0 || y == 0 || z == 0 || x == d.x() - 1 || y == d.y() - 1 || z == d.z() - 1) {
          seed(box.origin + Vec3i(x, y, z));
        }
      }
    }
  }
  while (!queue.empty()) {
    const Vec3i i = box.fromLinear(queue.front());
    queue.pop_front();
    for (const auto& n : kNeighbours6) {
      const Vec3i j = i + Vec3i(n[0], n[1], n[2]);
      if (box.contains(j)) seed(j);
    }
  }
  std::vector<uint8_t> solid(touch.size(), 0);
  for (size_t l = 0; l < solid.size(); ++l) {
    if (touch[l] & kTouchShrunk) {
      solid[l] = 1;
    } else if (touch[l] & kTouchGrown) {
      // The surface keeps at least v/2 - tolerance from the centre: a well-conditioned query.
      solid[l] = windingNumber(mesh, voxelCenter(box.fromLinear(int64_t(l)), v)) > 0.5;
    } else {
      solid[l] = !outside[l];
    }
  }
  return solid;
}

}  // namespace

VoxelOccupancy voxelizeScene(const Scene& scene, double voxel_size_m) {
  FORESIGHT_CHECK(voxel_size_m > 0.0, "voxel size must be positive");
  VoxelOccupancy occ;
  occ.voxel_size_m = voxel_size_m;
  occ.box = VoxelBox::covering(scene.bounds, voxel_size_m);
  // Dense boxes: their size is checked before they are allocated (a 400 m floor at 5 cm needed
  // minutes and gigabytes).
  auto refuseHuge = [&](const VoxelBox& b, const std::string& what) {
    if ((b.dims.array() > 0).all() &&
        double(b.dims.x()) * double(b.dims.y()) * double(b.dims.z()) <= double(kMaxGroundTruthVoxels)) {
      return;
    }
    throwInvalid("scene '" + scene.name + "' " + what,
                 "needs " + std::to_string(b.dims.x()) + " x " + std::to_string(b.dims.y()) + " x " +
                     std::to_string(b.dims.z()) + " ground-truth voxels of " +
                     std::to_string(voxel_size_m) + " m, more than the limit of " +
                     std::to_string(kMaxGroundTruthVoxels));
  };
  refuseHuge(occ.box, "bounds");
  occ.occupied.assign(size_t(occ.box.count()), 0);
  occ.label.assign(size_t(occ.box.count()), uint8_t(SemanticClass::kEmpty));
  for (const auto& object : scene.objects) {
    // Work in the object's own padded box so the interior fill sees an outside all around it.
    VoxelBox ob = VoxelBox::covering(object.mesh.bounds(), voxel_size_m);
    ob.origin -= Vec3i::Ones();
    ob.dims += Vec3i::Constant(2);
    refuseHuge(ob, "object '" + object.name + "'");
    std::vector<uint8_t> mask(size_t(ob.count()), 0);
    rasterizeSurface(object.mesh, ob, voxel_size_m, &mask);
    if (object.closed) {
      mask = solidFromSurface(object.mesh, mask, ob, voxel_size_m);
    }
    for (int64_t l = 0; l < ob.count(); ++l) {
      if (!mask[l]) continue;
      const Vec3i i = ob.fromLinear(l);
      if (!occ.box.contains(i)) continue;
      const int64_t g = occ.box.linear(i);
      occ.occupied[g] = 1;
      occ.label[g] = uint8_t(object.semantic_class);
    }
  }
  return occ;
}

std::vector<Explorable> floodFillExplorable(const VoxelOccupancy& occ, const Vec3d& start_W) {
  const VoxelBox& box = occ.box;
  const Vec3i start = voxelIndexOf(start_W, occ.voxel_size_m);
  char where[96];
  std::snprintf(where, sizeof(where), "start position (%.3f, %.3f, %.3f) m", start_W.x(),
                start_W.y(), start_W.z());
  if (!box.contains(start)) throwInvalid(where, "lies outside the scene's voxel box");
  if (occ.occupied[box.linear(start)]) {
    throwInvalid(where, "lies in an occupied voxel (inside furniture or a wall); move the start");
  }
  std::vector<Explorable> out(occ.occupied.size(), Explorable::kNo);
  std::deque<int64_t> queue{box.linear(start)};
  out[box.linear(start)] = Explorable::kFree;
  while (!queue.empty()) {
    const Vec3i i = box.fromLinear(queue.front());
    queue.pop_front();
    for (const auto& n : kNeighbours6) {
      const Vec3i j = i + Vec3i(n[0], n[1], n[2]);
      if (!box.contains(j)) continue;
      const int64_t l = box.linear(j);
      if (out[l] != Explorable::kNo) continue;
      if (occ.occupied[l]) {
        out[l] = Explorable::kOccupied;
      } else {
        out[l] = Explorable::kFree;
        queue.push_back(l);
      }
    }
  }
  return out;
}

GroundTruth computeGroundTruth(const Scene& scene, const GroundTruthConfig& config) {
  config.validate("ground_truth");
  GroundTruth gt;
  gt.occupancy = voxelizeScene(scene, config.voxel_size_m);
  gt.explorable = floodFillExplorable(gt.occupancy, scene.T_W_start.translation());
  gt.counts.voxels = gt.occupancy.box.count();
  for (size_t l = 0; l < gt.explorable.size(); ++l) {
    gt.counts.occupied += gt.occupancy.occupied[l];
    gt.counts.explorable_free += gt.explorable[l] == Explorable::kFree;
    gt.counts.explorable_occupied += gt.explorable[l] == Explorable::kOccupied;
  }
  return gt;
}

bool GroundTruth::clearOfOccupied(const Vec3d& p, double r) const {
  const double v = occupancy.voxel_size_m;
  const Vec3i lo = voxelIndexOf(p - Vec3d::Constant(r), v);
  const Vec3i hi = voxelIndexOf(p + Vec3d::Constant(r), v);
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Vec3i i(x, y, z);
        const Vec3d c0 = i.cast<double>() * v, c1 = c0 + Vec3d::Constant(v);
        if ((c0 - p).cwiseMax(p - c1).cwiseMax(Vec3d::Zero()).norm() > r) continue;
        if (!occupancy.box.contains(i) || occupancy.isOccupied(i)) return false;
      }
    }
  }
  return true;
}

}  // namespace foresight
