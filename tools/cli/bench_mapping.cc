// foresight bench mapping: the measured map against Open3D's ScalableTSDFVolume and OctoMap on
// the same frames, with speed, memory and map quality side by side. The only file that sees the
// reference libraries.
#include <octomap/octomap.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <open3d/pipelines/integration/UniformTSDFVolume.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "bench_mapping.h"
#include "foresight/mapping/map_metrics.h"
#include "foresight/mapping/tsdf_integrator.h"
#include "foresight/studies/camera_paths.h"
#include "foresight/io/scene_io.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight::cli {
namespace {

using Clock = std::chrono::steady_clock;

class Open3dStates : public VoxelStateQuery {
 public:
  Open3dStates(const open3d::pipelines::integration::ScalableTSDFVolume& v, double voxel, double trunc)
      : v_(v), voxel_(voxel), trunc_(trunc) {}
  VoxelState state(const Vec3i& i) const override {
    const int r = v_.volume_unit_resolution_;
    const Vec3i unit(i.x() >= 0 ? i.x() / r : (i.x() + 1) / r - 1, i.y() >= 0 ? i.y() / r : (i.y() + 1) / r - 1,
                     i.z() >= 0 ? i.z() / r : (i.z() + 1) / r - 1);
    const auto it = v_.volume_units_.find(unit);
    if (it == v_.volume_units_.end() || !it->second.volume_) return VoxelState::kUnknown;
    const Vec3i l = i - unit * r;
    const auto& vx = it->second.volume_->voxels_[size_t(l.x() * r * r + l.y() * r + l.z())];
    if (vx.weight_ <= 0) return VoxelState::kUnknown;
    return vx.tsdf_ * trunc_ <= voxel_ ? VoxelState::kOccupied : VoxelState::kFree;
  }

 private:
  const open3d::pipelines::integration::ScalableTSDFVolume& v_;
  double voxel_, trunc_;
};

class OctomapStates : public VoxelStateQuery {
 public:
  OctomapStates(const octomap::OcTree& t, double voxel) : t_(t), voxel_(voxel) {}
  VoxelState state(const Vec3i& i) const override {
    const Vec3d c = voxelCenter(i, voxel_);
    const octomap::OcTreeNode* n = t_.search(c.x(), c.y(), c.z());
    if (!n) return VoxelState::kUnknown;
    return t_.isNodeOccupied(n) ? VoxelState::kOccupied : VoxelState::kFree;
  }

 private:
  const octomap::OcTree& t_;
  double voxel_;
};

struct Row {
  std::string name;
  double ms_per_frame = 0;
  int frames = 0;
  double memory_mb = 0;
  MapMetrics m;
};

void printRow(const Row& r) {
  std::printf("%-26s %6d %10.1f %10.1f %9.5f %9.5f %9.5f %9.5f\n", r.name.c_str(), r.frames,
              r.ms_per_frame, r.memory_mb, r.m.precision_free, r.m.recall_occupied,
              r.m.recall_occupied_all, r.m.coverage);
}

}  // namespace

void benchMapping(const ForesightConfig& c, int frames, int reference_stride) {
  const Scene scene = resolveScene(c.scene);
  const GroundTruth gt = computeGroundTruth(scene, c.ground_truth);
  RgbdCameraConfig cam_cfg = c.camera;
  const RgbdCamera camera(scene, cam_cfg);
  const auto poses = roomLoopPoses(scene, c.camera.T_B_C, frames);
  const CameraIntrinsics& K = cam_cfg.intrinsics;
  const TsdfMapConfig map_cfg = c.mapping.mapConfig(c.ground_truth.voxel_size_m);
  const TsdfIntegratorConfig int_cfg = c.mapping.integrator;
  const double max_range = int_cfg.max_range_m, trunc = map_cfg.truncation_m, v = map_cfg.voxel_size_m;
  std::printf("scene '%s'; %d frames %dx%d on a loop in '%s'; voxel %.2f m, truncation %.2f m, "
              "max range %.1f m\n",
              scene.name.c_str(), frames, K.width, K.height,
              scene.rooms.empty() ? "scene" : scene.rooms.front().name.c_str(), v, trunc, max_range);
  std::vector<Row> rows;
  RgbdFrame f;  // reused by every method's render loop

  auto timeForesight = [&](const std::string& name, bool reference, int threads, int stride) {
    TsdfIntegratorConfig ic = int_cfg;
    ic.num_threads = threads;
    TsdfMap map(map_cfg);
    const ProjectiveTsdfIntegrator fast(ic, K);
    const RaycastTsdfIntegrator slow(ic, K);
    double total = 0;
    int n = 0;
    for (size_t i = 0; i < poses.size(); i += size_t(stride)) {
      camera.renderInto(poses[i], c.seed, i, &f);
      const auto t0 = Clock::now();
      if (reference) {
        slow.integrate(f, &map);
      } else {
        fast.integrate(f, &map);
      }
      total += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      ++n;
    }
    Row r{name, total / n, n, double(map.layer().numBlocks() * sizeof(Block<TsdfVoxel>)) / 1e6,
          computeMapMetrics(map, gt)};
    rows.push_back(r);
  };
  timeForesight("foresight projective 1t", false, 1, 1);
  timeForesight("foresight projective 2t", false, 2, 1);
  timeForesight("foresight raycast ref", true, 1, reference_stride);

  {  // Open3D, same voxel size, truncation and max depth (OpenMP threads: both cores).
    open3d::pipelines::integration::ScalableTSDFVolume vol(
        v, trunc, open3d::pipelines::integration::TSDFVolumeColorType::RGB8, kBlockSizeVoxels);
    const open3d::camera::PinholeCameraIntrinsic intr(K.width, K.height, K.fx, K.fy, K.cx - 0.5,
                                                      K.cy - 0.5);
    double total = 0;
    for (size_t i = 0; i < poses.size(); ++i) {
      camera.renderInto(poses[i], c.seed, i, &f);
      open3d::geometry::Image depth, color;
      depth.Prepare(K.width, K.height, 1, 4);
      color.Prepare(K.width, K.height, 3, 1);
      std::memcpy(depth.data_.data(), f.depth.data.data(), f.depth.size() * sizeof(float));
      std::memcpy(color.data_.data(), f.color.data.data(), f.color.size() * 3);
      const auto t0 = Clock::now();
      const auto rgbd = open3d::geometry::RGBDImage::CreateFromColorAndDepth(color, depth, 1.0,
                                                                            max_range, false);
      vol.Integrate(*rgbd, intr, f.T_W_C.inverse().matrix());
      total += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }
    const double mb = double(vol.volume_units_.size()) * std::pow(kBlockSizeVoxels, 3) *
                      sizeof(open3d::geometry::TSDFVoxel) / 1e6;
    rows.push_back({"open3d scalable tsdf", total / poses.size(), int(poses.size()), mb,
                    computeMapMetrics(Open3dStates(vol, v, trunc), gt)});
  }
  {  // OctoMap, same resolution and max range, full point clouds.
    octomap::OcTree tree(v);
    double total = 0;
    for (size_t i = 0; i < poses.size(); ++i) {
      camera.renderInto(poses[i], c.seed, i, &f);
      octomap::Pointcloud cloud;
      for (int pv = 0; pv < K.height; ++pv) {
        for (int pu = 0; pu < K.width; ++pu) {
          const float d = f.depth.at(pu, pv);
          if (d <= 0) continue;
          const Vec3d p = f.T_W_C * (K.pixelRay(pu, pv) * d);
          cloud.push_back(float(p.x()), float(p.y()), float(p.z()));
        }
      }
      const Vec3d o = f.T_W_C.translation();
      const auto t0 = Clock::now();
      tree.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())),
                            max_range);
      total += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }
    rows.push_back({"octomap insertPointCloud", total / poses.size(), int(poses.size()),
                    double(tree.memoryUsage()) / 1e6, computeMapMetrics(OctomapStates(tree, v), gt)});
  }

  std::printf("%-26s %6s %10s %10s %9s %9s %9s %9s\n", "method", "frames", "ms/frame", "map MB",
              "prec.free", "rec.occ", "rec.occ*", "coverage");
  for (const Row& r : rows) printRow(r);
  std::printf("(rec.occ: in observed regions, eq. 4.6; rec.occ*: over all explorable occupied)\n");
  const double fast2 = rows[1].ms_per_frame;
  std::printf("speed-up of foresight projective (2 threads): %.2fx vs Open3D, %.1fx vs OctoMap, "
              "%.1fx vs its own raycast reference\n",
              rows[3].ms_per_frame / fast2, rows[4].ms_per_frame / fast2, rows[2].ms_per_frame / fast2);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::printf("process peak RSS %.0f MB (all maps of the run)\n", u.ru_maxrss / 1024.0);
  std::printf("note: Open3D updates only a band around surfaces; Foresight and OctoMap also carve "
              "free space to %.0f m.\n", max_range);
}

}  // namespace foresight::cli
