#include "foresight/mapping/tsdf_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foresight/common/check.h"
#include "foresight/common/parallel.h"
#include "foresight/mapping/voxel_ray.h"

namespace foresight {

void TsdfIntegratorConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".min_range_m", min_range_m, 0.0, 10.0);
  requireInRange(prefix + ".max_range_m", max_range_m, min_range_m + 0.01, 50.0);
  requireInRange(prefix + ".dropoff_epsilon_m", dropoff_epsilon_m, 0.0, 1.0);
  requireInRange(prefix + ".behind_surface_m", behind_surface_m, 0.0, 10.0);
  requireAbove(prefix + ".max_weight", max_weight, 0.0);
  requireInRange(prefix + ".num_threads", num_threads, 1, 256);
}

void fuseTsdfVoxel(float sdf, float weight, const Rgb* color, float max_weight, TsdfVoxel* v) {
  const float w_sum = v->weight + weight;
  v->distance = (v->distance * v->weight + sdf * weight) / w_sum;
  if (color) {
    const float a = weight / w_sum;
    // Values stay in [0, 255], so +0.5 and truncation round, cheaper than std::lround.
    auto mix = [a](uint8_t old, uint8_t now) {
      return uint8_t(float(old) + a * (float(now) - float(old)) + 0.5f);
    };
    v->color = {mix(v->color.r, color->r), mix(v->color.g, color->g), mix(v->color.b, color->b)};
  }
  v->weight = std::min(w_sum, max_weight);
}

namespace {

// The update rule both integrators share: truncated SDF along the ray, weight, drop-off.
struct UpdateRule {
  float truncation, dropoff_eps, max_weight;
  float behind;  ///< along-ray limit behind the measured point (infinite: none)
  bool inverse_square, dropoff;

  UpdateRule(const TsdfIntegratorConfig& c, const TsdfMapConfig& m)
      : truncation(float(m.truncation_m)),
        dropoff_eps(float(c.dropoff_epsilon_m > 0 ? c.dropoff_epsilon_m : m.voxel_size_m)),
        max_weight(float(c.max_weight)),
        behind(c.behind_surface_m > 0 ? float(c.behind_surface_m)
                                       : std::numeric_limits<float>::infinity()),
        inverse_square(c.weighting == TsdfWeighting::kInverseSquare),
        dropoff(c.weight_dropoff) {}

  // `sdf` along the ray, `depth` the measured planar depth, `color()` the pixel's colour, read
  // only inside the truncation band: as in Voxblox, a voxel in front of the band (the free space
  // most of a frame's voxels are) keeps its colour, and the colour image is not read for it
  // (that read was the integrator's costliest cache miss). False if the voxel is too far behind
  // the surface to update.
  template <typename ColorFn>
  bool apply(float sdf, float depth, const ColorFn& color, TsdfVoxel* v) const {
    if (sdf < -truncation) return false;
    sdf = std::min(sdf, truncation);
    float w = inverse_square ? 1.0f / (depth * depth) : 1.0f;
    if (dropoff && sdf < -dropoff_eps) w *= (truncation + sdf) / (truncation - dropoff_eps);
    if (!(w > 0.0f)) return false;
    if (sdf < truncation) {
      const Rgb c = color();
      fuseTsdfVoxel(sdf, w, &c, max_weight, v);
    } else {
      fuseTsdfVoxel(sdf, w, nullptr, max_weight, v);
    }
    return true;
  }
};

bool validDepth(float d) { return std::isfinite(d) && d > 0.0f; }

// |cos| of the incidence angle on a grid of 4x4-pixel cells: the normal at each cell centre
// from the back-projected pixels 2 px to either side (a 4 px baseline keeps the estimate usable
// under depth noise, where 1 px neighbours at 5 m are 1.6 cm apart for 15 mm of noise), 1 where
// a neighbour is missing or across a depth jump (no plane to project on).
constexpr int kCosineCell = 4;

class IncidenceCosines {
 public:
  IncidenceCosines() = default;
  IncidenceCosines(const DepthImage& depth, const CameraIntrinsics& K, int threads)
      : cols_((depth.width + kCosineCell - 1) / kCosineCell),
        rows_((depth.height + kCosineCell - 1) / kCosineCell),
        cos_(size_t(cols_) * size_t(rows_), 1.0f),
        normals_(size_t(cols_) * size_t(rows_), Eigen::Vector3f::Zero()) {
    std::vector<float> xs(size_t(depth.width)), ys(size_t(depth.height));
    for (int u = 0; u < depth.width; ++u) xs[size_t(u)] = float((u + 0.5 - K.cx) / K.fx);
    for (int v = 0; v < depth.height; ++v) ys[size_t(v)] = float((v + 0.5 - K.cy) / K.fy);
    auto point = [&](int u, int v, float d) {
      return Eigen::Vector3f(xs[size_t(u)] * d, ys[size_t(v)] * d, d);
    };
    const int h = kCosineCell / 2;
    parallelFor(threads, [&](int k) {
      for (int j = rows_ * k / threads; j < rows_ * (k + 1) / threads; ++j) {
        for (int i = 0; i < cols_; ++i) {
          const int u = i * kCosineCell + h, v = j * kCosineCell + h;
          if (u - h < 0 || v - h < 0 || u + h >= depth.width || v + h >= depth.height) continue;
          const float d = depth.at(u, v);
          const float l = depth.at(u - h, v), r = depth.at(u + h, v);
          const float t = depth.at(u, v - h), b = depth.at(u, v + h);
          if (!validDepth(d) || !validDepth(l) || !validDepth(r) || !validDepth(t) || !validDepth(b)) continue;
          // A jump of more than 10 % of the depth across the baseline is an edge, not a slope.
          if (std::abs(l - r) > 0.2f * d || std::abs(t - b) > 0.2f * d) continue;
          const Eigen::Vector3f n = (point(u + h, v, r) - point(u - h, v, l))
                                        .cross(point(u, v + h, b) - point(u, v - h, t));
          const Eigen::Vector3f ray = point(u, v, d);
          const float nn = n.norm() * ray.norm();
          if (nn > 0.0f) {
            const size_t cell = size_t(j) * size_t(cols_) + size_t(i);
            cos_[cell] = std::max(0.1f, std::abs(n.dot(ray)) / nn);
            // Unit normal in the camera frame, facing the camera (the free side).
            normals_[cell] = (n.dot(ray) > 0.0f ? -n : n).normalized();
          }
        }
      }
    });
  }
  float at(int u, int v) const {
    if (cos_.empty()) return 1.0f;
    return cos_[size_t(v / kCosineCell) * size_t(cols_) + size_t(u / kCosineCell)];
  }
  /// World-frame unit normal at the pixel's cell (after toWorld), zero where none could be
  /// estimated.
  const Eigen::Vector3f& worldNormal(int u, int v) const {
    return normals_[size_t(v / kCosineCell) * size_t(cols_) + size_t(u / kCosineCell)];
  }
  /// Rotates the camera-frame normals into the world once per cell (not once per pixel).
  void toWorld(const Eigen::Matrix3f& R_W_C) {
    for (auto& n : normals_) n = R_W_C * n;
  }
  bool empty() const { return cos_.empty(); }

 private:
  int cols_ = 0, rows_ = 0;
  std::vector<float> cos_;  // empty: normal projection off, every cosine 1
  std::vector<Eigen::Vector3f> normals_;
};



// Depth at continuous image coordinates (pixel centres at i + 0.5): bilinear between the four
// nearest pixels when they are valid and on one surface, else the nearest pixel. Bilinear keeps
// the voxel's own ray: with the nearest pixel, an oblique surface seen 5 m away at 320 px put
// the first free voxel up to 7 cm off (thesis resolution halves that, not removes it).
float sampleDepth(const DepthImage& depth, float uf, float vf) {
  const float x = uf - 0.5f, y = vf - 0.5f;
  const int u0 = int(std::floor(x)), v0 = int(std::floor(y));
  const float nearest = depth.at(std::min(int(uf), depth.width - 1), std::min(int(vf), depth.height - 1));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= depth.width || v0 + 1 >= depth.height) return nearest;
  const float a = depth.at(u0, v0), b = depth.at(u0 + 1, v0);
  const float c = depth.at(u0, v0 + 1), d = depth.at(u0 + 1, v0 + 1);
  if (!validDepth(a) || !validDepth(b) || !validDepth(c) || !validDepth(d)) return nearest;
  const float lo = std::min({a, b, c, d}), hi = std::max({a, b, c, d});
  if (hi - lo > 0.05f * lo + 0.02f) return nearest;  // a depth edge: do not blend two surfaces
  const float fx = x - float(u0), fy = y - float(v0);
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

Rgb pixelColor(const RgbdFrame& f, int u, int v) {
  return f.color.size() == f.depth.size() ? f.color.at(u, v) : Rgb{128, 128, 128};
}

}  // namespace

namespace {

// The voxel holding each measured point gets the point-to-plane distance of its centre to the
// measured surface. Centre projection alone misses voxels a surface only clips near a convex
// edge (the underside of a lintel, a table's edge): the ray through their centre passes the
// edge and reports free space. Serial in pixel order, so deterministic; every 2nd pixel.
constexpr int kSurfaceRowStride = 2;  // every 2nd row: 0.9965 vs 0.9970 free precision for half the cost

struct SurfaceUpdate {
  Block<TsdfVoxel>* block;
  int local;
  int owner;  // the thread that applies it
  float sdf, depth;
  Rgb color;
};

// Fuses a surface point's update and counts the hit (TsdfVoxel::hits, saturating).
void applySurfaceUpdate(const UpdateRule& rule, const SurfaceUpdate& u) {
  TsdfVoxel* v = &u.block->voxels[size_t(u.local)];
  if (rule.apply(u.sdf, u.depth, [&] { return u.color; }, v) && v->hits < 255) ++v->hits;
}

// Voxels holding measured points get the point-to-plane distance of their centre to the
// measured surface. Centre projection alone misses voxels a surface only clips near a convex
// edge (the underside of a lintel, a table's edge): the ray through their centre passes the
// edge and reports free space. Updates are computed in parallel over rows, then applied by
// threads that each own a share of the blocks, every thread in pixel order: deterministic.
void surfacePointPass(const RgbdFrame& frame, const CameraIntrinsics& K,
                      const IncidenceCosines& cosines, const UpdateRule& rule, float min_r,
                      float max_r, int threads, TsdfMap* map) {
  const double v = map->config().voxel_size_m;
  const Mat3d R = frame.T_W_C.linear();
  const Vec3d o = frame.T_W_C.translation();
  // updates[producer * threads + owner]: each applier reads only its own lists, in producer
  // order, which is pixel order.
  std::vector<std::vector<SurfaceUpdate>> updates(static_cast<size_t>(threads * threads));
  std::vector<std::vector<std::pair<Vec3i, SurfaceUpdate>>> missing(static_cast<size_t>(threads));
  const Eigen::Matrix3f Rf = R.cast<float>();
  const Eigen::Vector3f of = o.cast<float>();
  const Eigen::Vector3f col0 = Rf.col(0), col1 = Rf.col(1), col2 = Rf.col(2);
  const float vf = float(v), inv_v = 1.0f / vf;
  std::vector<float> xs(size_t(K.width));
  for (int u = 0; u < K.width; ++u) xs[size_t(u)] = float((u + 0.5 - K.cx) / K.fx);
  parallelFor(threads, [&](int k) {
    // Filled locally and moved out at the end: the producers' vector headers side by side in
    // `updates` shared cache lines, and every push_back bounced them between the cores.
    std::vector<std::vector<SurfaceUpdate>> mine(static_cast<size_t>(threads));
    std::vector<std::pair<Vec3i, SurfaceUpdate>> mine_missing;
    for (auto& list : mine) list.reserve(size_t(K.width * K.height / threads / threads / 4));
    for (int pv = K.height * k / threads; pv < K.height * (k + 1) / threads; ++pv) {
      if (pv % kSurfaceRowStride != 0) continue;
      Vec3i last_voxel(std::numeric_limits<int>::min(), 0, 0);
      Vec3i last_block(std::numeric_limits<int>::min(), 0, 0);
      Block<TsdfVoxel>* block = nullptr;
      int owner = 0;
      const Eigen::Vector3f row = float((pv + 0.5 - K.cy) / K.fy) * col1 + col2;
      for (int pu = 0; pu < K.width; ++pu) {
        const float d = frame.depth.at(pu, pv);
        if (!validDepth(d) || d < min_r || d > max_r) continue;
        const Eigen::Vector3f& n_W = cosines.worldNormal(pu, pv);
        if (n_W.squaredNorm() == 0.0f) continue;
        // R (d (x_u, y_v, 1)) + o with the row's terms factored out.
        const Eigen::Vector3f p_W = d * (xs[size_t(pu)] * col0 + row) + of;
        const Vec3i voxel(int(std::floor(p_W.x() * inv_v)), int(std::floor(p_W.y() * inv_v)),
                          int(std::floor(p_W.z() * inv_v)));
        if (voxel == last_voxel) continue;  // neighbours in a row mostly share the voxel
        last_voxel = voxel;
        const Vec3i b = blockIndexOf(voxel);
        if (b != last_block) {
          // Read-only lookups may run concurrently; allocation happens after the join.
          block = map->layer().block(b);
          owner = int(BlockIndexHash{}(b) % size_t(threads));
          last_block = b;
        }
        const Eigen::Vector3f c_W = (voxel.cast<float>() + Eigen::Vector3f::Constant(0.5f)) * vf;
        const float sdf = n_W.dot(c_W - p_W);
        const SurfaceUpdate u{block, localLinearIndex(voxel), owner, sdf, d, pixelColor(frame, pu, pv)};
        if (block) {
          mine[size_t(owner)].push_back(u);
        } else {
          mine_missing.emplace_back(voxel, u);
        }
      }
    }
    for (int j = 0; j < threads; ++j) updates[size_t(k * threads + j)] = std::move(mine[size_t(j)]);
    missing[size_t(k)] = std::move(mine_missing);
  });
  for (auto& list : missing) {  // rare: points in blocks no ray walk reached
    for (auto& [voxel, u] : list) u.block = map->layer().allocateBlock(blockIndexOf(voxel));
  }
  parallelFor(threads, [&](int k) {
    for (int list = 0; list < threads; ++list) {
      for (const SurfaceUpdate& u : updates[size_t(list * threads + k)]) {
        applySurfaceUpdate(rule, u);
        map->layer().markModified(u.block);  // this thread owns the block
      }
      for (const auto& [voxel, u] : missing[size_t(list)]) {
        if (u.owner == k) applySurfaceUpdate(rule, u);
      }
    }
  });
}

}  // namespace

ProjectiveTsdfIntegrator::ProjectiveTsdfIntegrator(const TsdfIntegratorConfig& config,
                                                   const CameraIntrinsics& intrinsics)
    : config_(config), K_(intrinsics) {
  config_.validate("integrator");
  K_.validate("integrator.intrinsics");
}

void ProjectiveTsdfIntegrator::integrate(const RgbdFrame& frame, TsdfMap* map) const {
  FORESIGHT_CHECK(frame.depth.width == K_.width && frame.depth.height == K_.height,
                  "depth image size differs from the intrinsics");
  const TsdfMapConfig& mc = map->config();
  const UpdateRule rule(config_, mc);
  const double block_m = mc.voxel_size_m * kBlockSizeVoxels;
  const float min_r = float(config_.min_range_m), max_r = float(config_.max_range_m);

  // 1. Blocks the frame's rays reach: a block-level walk along every 8th pixel's ray and the
  //    image border (rays 8 px apart are < 13 cm apart at 5 m, against 1.28 m blocks), marked
  //    in a dense flag grid over the frustum's bounding box, one per thread, then OR-ed and read
  //    in (z, y, x) order: sorted without sorting.
  const Vec3d o = frame.T_W_C.translation();
  const double reach = config_.max_range_m + mc.truncation_m;
  Aabb frustum;
  frustum.extend(o);
  for (const auto& corner : {Vec2d(0, 0), Vec2d(K_.width, 0), Vec2d(0, K_.height),
                             Vec2d(K_.width, K_.height)}) {
    const Vec3d ray((corner.x() - K_.cx) / K_.fx, (corner.y() - K_.cy) / K_.fy, 1.0);
    frustum.extend(o + frame.T_W_C.linear() * (reach * ray));
  }
  const VoxelBox grid = VoxelBox::covering(frustum, block_m);
  const int threads = std::max(1, config_.num_threads);
  std::vector<std::vector<uint8_t>> marks(size_t(threads), std::vector<uint8_t>(size_t(grid.count()), 0));
  auto addRay = [&](int u, int v, std::vector<uint8_t>* mark) {
    const float d = frame.depth.at(u, v);
    if (!validDepth(d) || d < min_r) return;
    double t_end;
    if (d <= max_r) {
      t_end = d + mc.truncation_m;
    } else if (config_.carve_beyond_max_range) {
      t_end = max_r;
    } else {
      return;
    }
    const Vec3d dir = frame.T_W_C.linear() * K_.pixelRay(u, v);
    traverseCells(o + config_.min_range_m * dir, o + t_end * dir, block_m, [&](const Vec3i& b) {
      if (grid.contains(b)) (*mark)[size_t(grid.linear(b))] = 1;
      return true;
    });
  };
  constexpr int kStride = 8;
  parallelFor(threads, [&](int k) {
    std::vector<uint8_t>* mark = &marks[size_t(k)];
    for (int v = K_.height * k / threads; v < K_.height * (k + 1) / threads; ++v) {
      if (v % kStride != 0 && v != K_.height - 1) continue;
      for (int u = 0; u < K_.width; u += kStride) addRay(u, v, mark);
      addRay(K_.width - 1, v, mark);
    }
  });
  std::vector<Vec3i> blocks;
  for (int64_t l = 0; l < grid.count(); ++l) {
    bool any = false;
    for (const auto& m : marks) any = any || m[size_t(l)];
    if (any) blocks.push_back(grid.fromLinear(l));
  }
  std::vector<Block<TsdfVoxel>*> targets;
  targets.reserve(blocks.size());
  for (const Vec3i& b : blocks) targets.push_back(map->layer().allocateBlock(b));

  // 2. Every voxel of those blocks, projected once. Blocks are independent, so the split over
  //    threads cannot change the result.
  const Transform T_C_W = frame.T_W_C.inverse();
  const Eigen::Matrix3f R = T_C_W.linear().cast<float>();
  const Eigen::Vector3f t = T_C_W.translation().cast<float>();
  const float fx = float(K_.fx), fy = float(K_.fy), cx = float(K_.cx), cy = float(K_.cy);
  const float vs = float(mc.voxel_size_m);
  IncidenceCosines cosines = config_.normal_projection
                                 ? IncidenceCosines(frame.depth, K_, config_.num_threads)
                                 : IncidenceCosines();
  cosines.toWorld(frame.T_W_C.linear().cast<float>());
  const Eigen::Vector3f step_x = R.col(0) * vs;
  auto processBlock = [&](Block<TsdfVoxel>* block) {
    const Eigen::Vector3f origin_W = (block->index * kBlockSizeVoxels).cast<float>() * vs;
    Eigen::Vector3f c_C = Eigen::Vector3f::Zero();
    for (int local = 0; local < kVoxelsPerBlock; ++local) {
      const int x = local % kBlockSizeVoxels;
      if (x == 0) {  // start of a row: full transform; along the row: one addition per voxel
        const int y = (local / kBlockSizeVoxels) % kBlockSizeVoxels,
                  z = local / (kBlockSizeVoxels * kBlockSizeVoxels);
        c_C = R * (origin_W + vs * Eigen::Vector3f(0.5f, y + 0.5f, z + 0.5f)) + t;
      } else {
        c_C += step_x;
      }
      const float zc = c_C.z();
      if (zc < min_r) continue;
      const float uf = fx * c_C.x() / zc + cx, vf = fy * c_C.y() / zc + cy;
      if (!(uf >= 0.0f && vf >= 0.0f && uf < float(K_.width) && vf < float(K_.height))) continue;
      const int u = int(uf), v = int(vf);
      const float d = sampleDepth(frame.depth, uf, vf);
      if (!validDepth(d) || d < min_r) continue;
      const float along = c_C.norm() / zc;  // ray length per unit of planar depth
      float sdf, depth;
      if (d <= max_r) {
        if ((zc - d) * along > rule.behind) continue;
        sdf = (d - zc) * along * cosines.at(u, v);
        depth = d;
      } else {
        if (!config_.carve_beyond_max_range || zc > max_r) continue;
        sdf = rule.truncation;
        depth = max_r;
      }
      rule.apply(sdf, depth, [&] { return pixelColor(frame, u, v); }, &block->voxels[size_t(local)]);
    }
  };
  const int workers = std::min<int>(threads, int(targets.size()));
  if (workers <= 1) {
    for (auto* b : targets) processBlock(b);
  } else {
    parallelFor(workers, [&](int k) {
      const size_t begin = targets.size() * size_t(k) / size_t(workers);
      const size_t end = targets.size() * size_t(k + 1) / size_t(workers);
      for (size_t i = begin; i < end; ++i) processBlock(targets[i]);
    });
  }
  if (!cosines.empty() && config_.surface_point_updates) {
    surfacePointPass(frame, K_, cosines, rule, min_r, max_r, threads, map);
  }
}

RaycastTsdfIntegrator::RaycastTsdfIntegrator(const TsdfIntegratorConfig& config,
                                             const CameraIntrinsics& intrinsics)
    : config_(config), K_(intrinsics) {
  config_.validate("integrator");
  K_.validate("integrator.intrinsics");
}

void RaycastTsdfIntegrator::integrate(const RgbdFrame& frame, TsdfMap* map) const {
  FORESIGHT_CHECK(frame.depth.width == K_.width && frame.depth.height == K_.height,
                  "depth image size differs from the intrinsics");
  const TsdfMapConfig& mc = map->config();
  const UpdateRule rule(config_, mc);
  const double v = mc.voxel_size_m;
  const Vec3d o = frame.T_W_C.translation();
  const IncidenceCosines cosines =
      config_.normal_projection ? IncidenceCosines(frame.depth, K_, 1) : IncidenceCosines();
  for (int pv = 0; pv < K_.height; ++pv) {
    for (int pu = 0; pu < K_.width; ++pu) {
      const float d = frame.depth.at(pu, pv);
      if (!validDepth(d) || d < config_.min_range_m) continue;
      const Vec3d dir = frame.T_W_C.linear() * K_.pixelRay(pu, pv);  // planar depth 1
      const bool clearing = d > config_.max_range_m;
      if (clearing && !config_.carve_beyond_max_range) continue;
      const Vec3d p = o + double(clearing ? config_.max_range_m : d) * dir;
      const Vec3d unit = dir.normalized();
      const double cos_inc = cosines.at(pu, pv);
      // The update reaches -truncation at truncation / cos behind the point along the ray, or
      // stops at the behind-surface limit.
      const double behind = std::min(mc.truncation_m / cos_inc, double(rule.behind));
      const Vec3d end = clearing ? p : Vec3d(p + behind * unit);
      const double dist_p = (p - o).norm();
      const float depth = float(clearing ? config_.max_range_m : d);
      const Rgb color = pixelColor(frame, pu, pv);
      traverseCells(o + config_.min_range_m * dir, end, v, [&](const Vec3i& cell) {
        // Voxblox's distance: along the ray, from the voxel centre's projection to the point.
        const double along_v = (voxelCenter(cell, v) - o).dot(unit);
        if (!clearing && along_v - dist_p > rule.behind) return true;
        const float sdf = clearing ? rule.truncation : float((dist_p - along_v) * cos_inc);
        rule.apply(sdf, depth, [&] { return color; }, &map->layer().allocateVoxel(cell));
        return true;
      });
    }
  }
}

}  // namespace foresight
