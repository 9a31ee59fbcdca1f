#include "foresight/pipeline/replay.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "foresight/common/atomic_file.h"
#include "foresight/common/semantic_class.h"
#include "foresight/io/record_csv.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/pipeline/config.h"
#include "foresight/planning/gain.h"
#include "replay_page.h"  // kReplayPageHtml, generated from tools/pipeline/replay/index.html

namespace foresight {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
std::string base64(const void* data, size_t n) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (size_t i = 0; i < n; i += 3) {
    const uint32_t a = p[i], b = i + 1 < n ? p[i + 1] : 0, c = i + 2 < n ? p[i + 2] : 0;
    const uint32_t w = (a << 16) | (b << 8) | c;
    out += k[(w >> 18) & 63];
    out += k[(w >> 12) & 63];
    out += i + 1 < n ? k[(w >> 6) & 63] : '=';
    out += i + 2 < n ? k[w & 63] : '=';
  }
  return out;
}

template <typename T>
std::string base64(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

nlohmann::ordered_json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

}  // namespace

ObservationTimes::ObservationTimes(const VoxelBox& box)
    : box_(box), measured_(size_t(box.count()), kInf), predicted_(size_t(box.count()), kInf) {}

namespace {

// Stamps `t` on every voxel of `layer` inside `box` that `seen` accepts and `times` has no time
// for, visiting only blocks written since the last call (`next_tick`): a voxel's weight never
// falls and a fused voxel stays fused, so a block nothing wrote holds nothing new. This pass
// runs every simulated second; over the whole map it was ~6 % of a large_flat episode, all of
// it reading blocks that had not changed. Each voxel is independent, so blocks go in the hash
// map's order, and a block's x-runs are contiguous in both its voxels and `times`.
template <typename VoxelT, typename Seen>
void stamp(const BlockLayer<VoxelT>& layer, const VoxelBox& box, float t, const Seen& seen,
           uint64_t* next_tick, std::vector<float>* times) {
  const Vec3i lo = box.origin, hi = box.origin + box.dims;
  float* out = times->data();
  const uint64_t since = *next_tick;
  *next_tick = layer.advanceTick() + 1;
  layer.forEachBlock([&](const Block<VoxelT>& block) {
    if (block.modified_tick < since) return;
    const Vec3i b0 = block.index * kBlockSizeVoxels;
    const Vec3i v0 = b0.cwiseMax(lo), v1 = (b0 + Vec3i::Constant(kBlockSizeVoxels)).cwiseMin(hi);
    if (!(v0.array() < v1.array()).all()) return;
    const int nx = v1.x() - v0.x();
    for (int z = v0.z(); z < v1.z(); ++z) {
      for (int y = v0.y(); y < v1.y(); ++y) {
        const Vec3i first(v0.x(), y, z);
        float* slot = out + box.linear(first);
        const VoxelT* voxel = &block.voxels[size_t(localLinearIndex(first))];
        for (int i = 0; i < nx; ++i) {
          if (slot[i] == kInf && seen(voxel[i])) slot[i] = t;
        }
      }
    }
  });
}

}  // namespace

void ObservationTimes::update(double t, const TsdfMap& measured, const PredictedMap* predicted) {
  const float min_weight = float(measured.config().min_weight);
  stamp(measured.layer(), box_, float(t),
        [&](const TsdfVoxel& v) { return v.weight >= min_weight; }, &measured_tick_, &measured_);
  if (predicted) {
    stamp(predicted->layer(), box_, float(t), [](const PredictedVoxel& v) { return v.observed; },
          &predicted_tick_, &predicted_);
  }
}

float ObservationTimes::measuredTime(const Vec3i& voxel) const {
  return box_.contains(voxel) ? measured_[size_t(box_.linear(voxel))] : kInf;
}

float ObservationTimes::predictedTime(const Vec3i& voxel) const {
  return box_.contains(voxel) ? predicted_[size_t(box_.linear(voxel))] : kInf;
}

ReplayVoxels collectReplayVoxels(const TsdfMap& measured, const PredictedMap* predicted,
                                 const ObservationTimes& times, double end_s) {
  ReplayVoxels out;
  out.voxel_size_m = measured.config().voxel_size_m;
  const VoxelBox& box = times.box();
  auto stamp = [&](float t) { return std::isfinite(t) ? t : float(end_s); };
  for (const Vec3i& b : measured.layer().sortedBlockIndices()) {
    const auto* block = measured.layer().block(b);
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      const Vec3i v = voxelOfLocal(b, i);
      if (!box.contains(v)) continue;
      if (measured.stateOf(block->voxels[size_t(i)], measured.scoringOccupiedDistance()) !=
          VoxelState::kOccupied) {
        continue;
      }
      out.measured.push_back({v, stamp(times.measuredTime(v))});
    }
  }
  if (predicted) {
    for (const Vec3i& b : predicted->layer().sortedBlockIndices()) {
      const auto* block = predicted->layer().block(b);
      for (int i = 0; i < kVoxelsPerBlock; ++i) {
        const PredictedVoxel& p = block->voxels[size_t(i)];
        const Vec3i v = voxelOfLocal(b, i);
        if (!box.contains(v) || PredictedMap::stateOf(p) != VoxelState::kOccupied) continue;
        out.predicted.push_back({v, stamp(times.predictedTime(v)), p.log_odds, predicted->label(v)});
      }
    }
  }
  return out;
}

std::filesystem::path threeJsPath() {
  if (const char* p = std::getenv("FORESIGHT_THREE_JS")) return p;
  return "/usr/share/javascript/three";
}

void threeJsOrThrow() {
  const std::filesystem::path three = threeJsPath();
  for (const char* f : {"three.min.js", "examples/js/controls/OrbitControls.js"}) {
    if (!std::filesystem::is_regular_file(three / f)) {
      throw std::invalid_argument((three / f).string() +
                                  ": missing (install libjs-three: scripts/setup.sh)");
    }
  }
}

ReplayViewSummary writeReplayView(const std::filesystem::path& record_dir,
                                  const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  const fs::path voxels_file = record_dir / "replay_voxels.bin";
  if (!fs::exists(voxels_file)) {
    throw std::invalid_argument(voxels_file.string() +
                                ": missing (records written with explore --no-maps, a study's "
                                "record_maps: false, or before replays existed lack it; rerun "
                                "the episode)");
  }
  const ForesightConfig config = loadConfig(record_dir / "config.yaml");
  const ReplayVoxels voxels = parseReplayVoxels(readInputFile(voxels_file), voxels_file.string());
  const Scene scene = resolveScene(config.scene);

  const io::RecordCsv traj = io::readRecordCsv(record_dir / "trajectory.csv");
  const io::RecordCsv metrics = io::readRecordCsv(record_dir / "metrics.csv");
  const io::RecordCsv collisions = io::readRecordCsv(record_dir / "collisions.csv");
  threeJsOrThrow();
  const fs::path three = threeJsPath();

  // Path.
  std::vector<float> path_t, path_pos, path_yaw;
  {
    const size_t ct = traj.column("time_s"), cx = traj.column("x_m"), cy = traj.column("y_m"),
                 cz = traj.column("z_m"), cyaw = traj.column("yaw_rad");
    for (size_t i = 0; i < traj.rows.size(); ++i) {
      path_t.push_back(float(traj.number(i, ct)));
      for (size_t c : {cx, cy, cz}) path_pos.push_back(float(traj.number(i, c)));
      path_yaw.push_back(float(traj.number(i, cyaw)));
    }
  }
  // Scene triangles by class.
  std::vector<float> scene_pos;
  std::vector<uint8_t> scene_cls;
  for (const SceneObject& o : scene.objects) {
    for (const Eigen::Vector3i& t : o.mesh.triangles) {
      for (int k = 0; k < 3; ++k) {
        const Vec3f& p = o.mesh.vertices[size_t(t[k])];
        scene_pos.insert(scene_pos.end(), {p.x(), p.y(), p.z()});
      }
      scene_cls.push_back(uint8_t(o.semantic_class));
    }
  }
  // Voxels, sorted by first time (the page draws a prefix).
  const double vs = voxels.voxel_size_m;
  std::vector<size_t> order(voxels.measured.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return voxels.measured[a].time_s < voxels.measured[b].time_s;
  });
  std::vector<float> meas_pos, meas_t;
  for (size_t i : order) {
    const auto& m = voxels.measured[i];
    for (int k = 0; k < 3; ++k) meas_pos.push_back(float((m.voxel[k] + 0.5) * vs));
    meas_t.push_back(m.time_s);
  }
  order.resize(voxels.predicted.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return voxels.predicted[a].time_s < voxels.predicted[b].time_s;
  });
  std::vector<float> pred_pos, pred_t, pred_conf;
  std::vector<uint8_t> pred_label;
  for (size_t i : order) {
    const auto& p = voxels.predicted[i];
    for (int k = 0; k < 3; ++k) pred_pos.push_back(float((p.voxel[k] + 0.5) * vs));
    pred_t.push_back(p.time_s);
    pred_conf.push_back(float(1.0 / (1.0 + std::exp(-std::abs(double(p.log_odds))))));
    pred_label.push_back(p.label);
  }

  nlohmann::ordered_json meta;
  meta["record"] = fs::absolute(record_dir).lexically_normal().string();
  meta["approach"] = config.approach;
  meta["gain_set"] = gainSetName(config.planner.gain.set);
  meta["seed"] = config.seed;
  meta["scene"] = scene.name;
  // The slider's end: the last sample, or a collision after it (an episode stopped by one ends
  // between two camera frames).
  double end_s = path_t.empty() ? 0.0 : double(path_t.back());
  {
    const size_t ct = collisions.column("time_s");
    for (size_t i = 0; i < collisions.rows.size(); ++i) end_s = std::max(end_s, collisions.number(i, ct));
  }
  meta["duration_s"] = end_s;
  meta["voxel_size_m"] = vs;
  meta["bounds_min"] = {scene.bounds.min.x(), scene.bounds.min.y(), scene.bounds.min.z()};
  meta["bounds_max"] = {scene.bounds.max.x(), scene.bounds.max.y(), scene.bounds.max.z()};
  const CameraIntrinsics& K = config.camera.intrinsics;
  meta["intrinsics"] = {{"width", K.width}, {"height", K.height}, {"fx", K.fx},
                        {"fy", K.fy},       {"cx", K.cx},         {"cy", K.cy}};
  meta["frustum_depth_m"] = config.mapping.integrator.max_range_m;
  {
    const Eigen::Matrix4d M = config.camera.T_B_C.matrix();
    std::vector<double> rows;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) rows.push_back(M(r, c));
    }
    meta["T_B_C"] = rows;
  }
  nlohmann::ordered_json palette = nlohmann::ordered_json::array();
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    const Rgb rgb = semanticClassColor(SemanticClass(c));
    palette.push_back({rgb.r, rgb.g, rgb.b});
  }
  meta["class_colors"] = palette;
  {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    const size_t ct = collisions.column("time_s"), cx = collisions.column("x_m"),
                 cy = collisions.column("y_m"), cz = collisions.column("z_m"),
                 ccls = collisions.column("class");
    for (size_t i = 0; i < collisions.rows.size(); ++i) {
      list.push_back({{"time_s", collisions.number(i, ct)}, {"x", collisions.number(i, cx)},
                      {"y", collisions.number(i, cy)}, {"z", collisions.number(i, cz)},
                      {"class", collisions.rows[i][ccls]}});
    }
    meta["collisions"] = list;
  }
  {
    nlohmann::ordered_json m;
    const size_t ct = metrics.column("time_s"), cmap = metrics.column("map");
    const char* keys[] = {"coverage", "precision_free", "recall_occupied"};
    for (size_t i = 0; i < metrics.rows.size(); ++i) {
      const std::string& map = metrics.rows[i][cmap];
      if (map != "measured" && map != "completed") continue;
      m[map]["time_s"].push_back(metrics.number(i, ct));
      for (const char* k : keys) m[map][k].push_back(finiteOrNull(metrics.number(i, metrics.column(k))));
    }
    meta["metrics"] = m;
  }
  ReplayViewSummary s;
  s.path_points = path_t.size();
  s.measured_voxels = meas_t.size();
  s.predicted_voxels = pred_t.size();
  s.scene_triangles = scene_cls.size();
  meta["counts"] = {{"path_points", s.path_points},
                    {"measured_voxels", s.measured_voxels},
                    {"predicted_voxels", s.predicted_voxels},
                    {"scene_triangles", s.scene_triangles}};

  std::string js = "// Foresight replay data (foresight view): metadata and base64 typed arrays.\n";
  js += "window.FORESIGHT_REPLAY = {\"meta\": " + meta.dump() + ", \"b64\": {";
  const std::vector<std::pair<std::string, std::string>> arrays = {
      {"scene_positions", base64(scene_pos)},   {"scene_classes", base64(scene_cls)},
      {"measured_positions", base64(meas_pos)}, {"measured_times", base64(meas_t)},
      {"predicted_positions", base64(pred_pos)}, {"predicted_times", base64(pred_t)},
      {"predicted_labels", base64(pred_label)}, {"predicted_confidence", base64(pred_conf)},
      {"path_times", base64(path_t)},           {"path_positions", base64(path_pos)},
      {"path_yaw", base64(path_yaw)}};
  for (size_t i = 0; i < arrays.size(); ++i) {
    js += (i ? ",\n\"" : "\n\"") + arrays[i].first + "\": \"" + arrays[i].second + "\"";
  }
  js += "}};\n";
  ensureDirectory(out_dir);
  writeFileAtomic(out_dir / "replay_data.js", js);
  writeFileAtomic(out_dir / "three.min.js", readInputFile(three / "three.min.js"));
  writeFileAtomic(out_dir / "OrbitControls.js",
                  readInputFile(three / "examples/js/controls/OrbitControls.js"));
  writeFileAtomic(out_dir / "index.html", kReplayPageHtml);
  s.index_html = out_dir / "index.html";
  s.data_bytes = js.size();
  return s;
}

}  // namespace foresight
