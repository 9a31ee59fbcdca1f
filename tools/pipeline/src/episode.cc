#include "foresight/pipeline/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "foresight/mapping/map_views.h"
#include "foresight/mapping/mesh_extraction.h"
#include "foresight/common/atomic_file.h"
#include "foresight/io/git_revision.h"
#include "foresight/io/image_io.h"
#include "foresight/io/map_io.h"
#include "foresight/io/map_snapshot.h"
#include "foresight/io/record_text.h"
#include "foresight/io/scene_io.h"
#include "foresight/pipeline/coverage_curve.h"
#include "foresight/pipeline/perception.h"
#include "foresight/pipeline/rate_schedule.h"
#include "foresight/pipeline/replay.h"
#include "foresight/pipeline/ssc_setup.h"
#include "foresight/render/scene_snapshot.h"
#include "foresight/io/record_text.h"

namespace foresight {

namespace {

using io::fixed;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

nlohmann::ordered_json num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

double yawOf(const Transform& T_W_B) {
  const Vec3d x = T_W_B.linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace

struct Episode::State {
  Scene scene;
  GroundTruth gt;
  std::unique_ptr<TsdfMap> measured;
  std::unique_ptr<SscPredictor> predictor;
  std::unique_ptr<PredictedMap> predicted;
  std::unique_ptr<MapView> traversability, information;
  std::unique_ptr<InformativePlanner> planner;
  std::unique_ptr<Simulator> sim;
  std::unique_ptr<Perception> perception;
  /// When each voxel was first measured and first predicted (the replay's map growth).
  std::unique_ptr<ObservationTimes> observation_times;
  Approach approach;
};

Episode::Episode(const ForesightConfig& config) : config_(config), s_(std::make_unique<State>()) {
  config_.validate();
  State& s = *s_;
  s.approach = approachByName(config_.approach, "approach");
  s.scene = resolveScene(config_.scene);
  try {
    s.gt = computeGroundTruth(s.scene, config_.ground_truth);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument((config_.scene.file.empty() ? "scene '" + s.scene.name + "'"
                                                             : config_.scene.file) +
                                ": " + e.what());
  }
  const double v = config_.ground_truth.voxel_size_m;
  s.measured = std::make_unique<TsdfMap>(config_.mapping.mapConfig(v));
  if (config_.needsPrediction()) {
    s.predictor = makeSscPredictor(config_);
    s.predicted = std::make_unique<PredictedMap>(v, config_.fusion);
  }
  s.traversability = std::make_unique<MapView>(s.approach.traversability, s.measured.get(),
                                               s.predicted.get(), config_.fusion.confidence_threshold);
  s.information = std::make_unique<MapView>(s.approach.information, s.measured.get(),
                                            s.predicted.get(), config_.fusion.confidence_threshold);
  s.planner = std::make_unique<InformativePlanner>(config_.effectivePlanner(),
                                                   config_.camera.intrinsics, config_.seed);
  s.sim = std::make_unique<Simulator>(s.scene, config_.simulator, s.scene.T_W_start);
  // An episode that would collide at t = 0 measures nothing: refuse it before it runs.
  if (const std::vector<int> touching = s.sim->objectsTouchingVehicle(); !touching.empty()) {
    const Vec3d p = s.scene.T_W_start.translation();
    const int id = touching.front();
    const std::string name = id >= 0 && size_t(id) < s.scene.objects.size()
                                 ? "'" + s.scene.objects[size_t(id)].name + "'"
                                 : "the scene";
    throw std::invalid_argument(
        "scene '" + s.scene.name + "': the start pose (" + io::fixed(p.x(), 2) + ", " +
        io::fixed(p.y(), 2) + ", " + io::fixed(p.z(), 2) + ") touches " + name + " within " +
        "simulator.vehicle.collision_radius_m = " + io::fixed(config_.simulator.vehicle.collision_radius_m, 2) +
        " m: move the start or choose a smaller radius");
  }
  std::vector<PredictedMap*> predicted;
  if (s.predicted) predicted.push_back(s.predicted.get());
  s.perception = std::make_unique<Perception>(s.scene, config_, s.measured.get(),
                                              s.predictor.get(), std::move(predicted));
  s.observation_times = std::make_unique<ObservationTimes>(s.gt.occupancy.box);
}

Episode::~Episode() = default;

double Episode::explorableVolumeM3() const {
  return double(s_->gt.counts.explorable()) * s_->gt.voxelVolumeM3();
}

EpisodeResult Episode::run(const std::function<void(const std::string&)>& progress) {
  State& s = *s_;
  EpisodeResult r;
  const auto wall0 = Clock::now();
  const double duration = config_.episode.duration_s;
  const double camera_dt = 1.0 / config_.camera.rate_hz;
  RateSchedule eval_schedule(config_.episode.eval_period_s);
  // Stamps first-observed times once a simulated second (a replay slider's resolution); reads
  // the maps only.
  RateSchedule stamp_schedule(1.0);
  const PlanningMaps maps{s.measured.get(), s.predicted.get(), s.traversability.get(),
                          s.information.get()};

  // The segment being flown, as a reference in episode time.
  TrajectorySegment segment;
  double segment_t0 = 0.0;
  bool have_segment = false;
  Vec3d plan_position = s.scene.T_W_start.translation();
  double plan_yaw = yawOf(s.scene.T_W_start);
  const auto reference = [&](double t) {
    if (!have_segment) {
      TrajectoryPoint p;
      p.position_W = plan_position;
      p.yaw_rad = plan_yaw;
      return p;
    }
    return segment.at(t - segment_t0);
  };
  s.sim->setReference(reference);
  auto evaluate = [&](double t) {
    const auto t0 = Clock::now();
    // Each distinct map view is scored once; the approach's views reuse the scores of the
    // measured or predicted map when they are one of those. Scores use the ground truth's
    // occupied rule for the measured map (MeasuredRule::kScoring), not the planner's.
    std::map<MapViewKind, MapMetrics> scored;
    auto add = [&](const std::string& name, MapViewKind kind) {
      auto it = scored.find(kind);
      if (it == scored.end()) {
        const PredictedMap* predicted = kind == MapViewKind::kMeasured ? nullptr : s.predicted.get();
        const MapView view(kind, s.measured.get(), predicted, config_.fusion.confidence_threshold,
                           MeasuredRule::kScoring);
        it = scored.emplace(kind, computeMapMetrics(view, s.gt)).first;
      }
      r.samples.push_back({t, name, it->second});
    };
    add("measured", MapViewKind::kMeasured);
    r.coverage.emplace_back(t, r.samples.back().metrics.coverage);
    if (s.predicted) {
      add("predicted", MapViewKind::kPredicted);
      add("traversability", s.approach.traversability);
      add("information", s.approach.information);
      // The map with completions (measured where observed, else predicted), whatever the
      // approach plans on: what the paired study compares beside the measured map.
      add("completed", MapViewKind::kHierarchical);
      const MapView predicted(MapViewKind::kPredicted, s.measured.get(), s.predicted.get());
      const TsdfMap& measured = *s.measured;
      r.samples.push_back(
          {t, "predicted_unmeasured", computeMapMetrics(predicted, s.gt, [&](const Vec3i& v) {
             return measured.state(v) != VoxelState::kUnknown;
           })});
    }
    r.timing.evaluation += since(t0);
    if (progress) {
      std::ostringstream line;
      const double wall = since(wall0);
      line << "t " << fixed(t, 0) << "/" << fixed(duration, 0) << " s  coverage "
           << fixed(r.coverage.back().second, 3) << "  collisions " << s.sim->collisions().size()
           << "  real-time factor " << fixed(wall > 0 ? t / wall : 0.0, 1) << "x";
      progress(line.str());
    }
  };

  for (int64_t k = 0;; ++k) {
    const double t = k * camera_dt;
    if (t > duration + 1e-9) break;
    auto t0 = Clock::now();
    s.sim->advanceTo(t);
    r.timing.physics += since(t0);
    if (s.sim->stopped()) break;
    const Transform T_W_B = s.sim->T_W_B();
    const VehicleState vs = s.sim->state();
    if (!r.trajectory.empty()) r.path_length_m += (vs.position_W - r.trajectory.back().position_W).norm();
    {
      const TrajectoryPoint ref = reference(t);
      r.trajectory.push_back(
          {t, vs.position_W, vs.velocity_W, yawOf(T_W_B), ref.position_W, ref.yaw_rad});
    }
    s.perception->step(T_W_B, t, k);
    if (stamp_schedule.due(t)) {
      t0 = Clock::now();
      s.observation_times->update(t, *s.measured, s.predicted.get());
      r.timing.evaluation += since(t0);
    }
    if (eval_schedule.due(t)) evaluate(t);
    // Decide when the current segment has been flown.
    if (!have_segment || t + 1e-9 >= segment_t0 + segment.duration()) {
      if (have_segment) {
        plan_position = segment.end();
        plan_yaw = segment.endYaw();
      }
      t0 = Clock::now();
      const PlannerDecision d = s.planner->plan(plan_position, plan_yaw, maps);
      r.timing.planning += since(t0);
      ++r.decisions;
      r.explore_decisions += d.kind == PlannerDecision::Kind::kExplore;
      r.rotations += d.kind == PlannerDecision::Kind::kRotate;
      r.backtracks += d.kind == PlannerDecision::Kind::kBacktrack;
      r.routes += d.kind == PlannerDecision::Kind::kRoute;
      r.decision_log.push_back(
          {t, d.kind, d.value, d.completion_share, d.conventional, d.tree_nodes});
      segment = d.segment;
      segment_t0 = t;
      have_segment = true;
    }
  }
  r.sim_time_s = s.sim->time();
  r.collisions = s.sim->collisions();
  r.numerical_warnings = s.sim->numericalWarnings();
  r.ssc_runs = s.perception->sscRuns();
  const PerceptionTiming& pt = s.perception->timing();
  r.timing.render = pt.render;
  r.timing.tsdf = pt.tsdf;
  r.timing.ssc = pt.ssc;
  r.timing.fusion = pt.fusion;
  r.outcome = s.sim->stopped() ? "collision" : "completed";
  s.observation_times->update(r.sim_time_s, *s.measured, s.predicted.get());
  if (r.samples.empty() || r.samples.back().time_s < r.sim_time_s - 1e-9) evaluate(r.sim_time_s);
  r.timing.total = since(wall0);
  return r;
}

TrackingStatistics trackingStatistics(const std::vector<TrajectorySample>& trajectory) {
  TrackingStatistics ts;
  if (trajectory.empty()) return ts;
  std::vector<double> yaw, pos;
  yaw.reserve(trajectory.size());
  pos.reserve(trajectory.size());
  for (const TrajectorySample& p : trajectory) {
    yaw.push_back(std::abs(std::remainder(p.yaw_rad - p.ref_yaw_rad, 2 * M_PI)) * 180.0 / M_PI);
    pos.push_back((p.position_W - p.ref_position_W).norm());
  }
  // Nearest-rank quantiles: the value of a frame that was flown, not an interpolation.
  auto quantile = [](std::vector<double> v, double q) {
    const size_t rank = size_t(std::ceil(q * double(v.size())));  // 1-based
    const size_t k = std::min(v.size() - 1, rank > 0 ? rank - 1 : 0);
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
  };
  ts.yaw_error_deg_p50 = quantile(yaw, 0.5);
  ts.yaw_error_deg_p95 = quantile(yaw, 0.95);
  ts.yaw_error_deg_max = *std::max_element(yaw.begin(), yaw.end());
  ts.position_error_m_p50 = quantile(pos, 0.5);
  ts.position_error_m_p95 = quantile(pos, 0.95);
  ts.position_error_m_max = *std::max_element(pos.begin(), pos.end());
  return ts;
}

std::string episodeSummaryJson(const ForesightConfig& c, const EpisodeResult& r,
                               const std::string& scene_name) {
  nlohmann::ordered_json j;
  j["approach"] = c.approach;
  j["gain_set"] = gainSetName(c.planner.gain.set);
  j["ssc_model"] = c.ssc.network.model;
  j["seed"] = c.seed;
  j["scene"] = scene_name;
  j["outcome"] = r.outcome;
  j["sim_time_s"] = r.sim_time_s;
  j["path_length_m"] = r.path_length_m;
  j["collisions"] = r.collisions.size();
  j["decisions"] = {{"total", r.decisions}, {"explore", r.explore_decisions},
                    {"rotate", r.rotations}, {"backtrack", r.backtracks}};
  if (r.routes > 0) j["decisions"]["route"] = r.routes;
  {
    // Instrumentation (explore decisions made with a predicted map): the mean share of the
    // chosen branch's gain from the completion terms, and what the conventional gain would
    // have chosen on the same trees.
    using C = PlannerDecision::Counterfactual;
    int same = 0, same_start = 0, other = 0, would_not_fly = 0, n = 0;
    double share = 0;
    for (const DecisionSample& d : r.decision_log) {
      if (d.conventional == C::kNone) continue;
      ++n;
      share += d.completion_share;
      same += d.conventional == C::kSame;
      same_start += d.conventional == C::kOtherBranchSameStart;
      other += d.conventional == C::kOther;
      would_not_fly += d.conventional == C::kWouldNotFly;
    }
    if (n > 0) {
      j["completion_instrumentation"] = {
          {"explore_decisions", n},
          {"mean_completion_share", share / n},
          {"conventional_same", same},
          {"conventional_other_branch_same_start", same_start},
          {"conventional_other", other},
          {"conventional_would_not_fly", would_not_fly}};
    }
  }
  j["ssc_runs"] = r.ssc_runs;
  j["numerical_warnings"] = r.numerical_warnings;
  {
    const TrackingStatistics ts = trackingStatistics(r.trajectory);
    j["tracking"] = {{"yaw_error_deg", {{"p50", ts.yaw_error_deg_p50},
                                        {"p95", ts.yaw_error_deg_p95},
                                        {"max", ts.yaw_error_deg_max}}},
                     {"position_error_m", {{"p50", ts.position_error_m_p50},
                                           {"p95", ts.position_error_m_p95},
                                           {"max", ts.position_error_m_max}}}};
  }
  nlohmann::ordered_json cov = nlohmann::ordered_json::array();
  for (const auto& [t, v] : r.coverage) cov.push_back({{"time_s", t}, {"coverage", num(v)}});
  j["coverage_over_time"] = cov;
  // Exploration speed (DESIGN.md §7), from the measured map's coverage curve.
  j["coverage_auc"] = num(coverageAuc(r.coverage));
  j["coverage_auc_early"] = {{"window_s", c.episode.early_window_s},
                             {"value", num(coverageAuc(r.coverage, c.episode.early_window_s))}};
  j["time_to_coverage_s"] = {{"0.50", num(timeToCoverage(r.coverage, 0.5))},
                             {"0.75", num(timeToCoverage(r.coverage, 0.75))},
                             {"0.90", num(timeToCoverage(r.coverage, 0.9))}};
  j["longest_stall_below_0.90_s"] = longestStall(r.coverage, 0.9);
  for (const EpisodeSample& s : r.samples) {
    if (s.time_s != r.samples.back().time_s) continue;
    j["final"][s.map] = {{"coverage", num(s.metrics.coverage)},
                         {"observed_fraction", num(s.metrics.observed_fraction)},
                         {"precision_free", num(s.metrics.precision_free)},
                         {"recall_occupied", num(s.metrics.recall_occupied)},
                         {"iou_occupied", num(s.metrics.iou_occupied)},
                         {"miou", num(s.metrics.miou)}};
  }
  j["git_revision"] = gitRevision();
  return j.dump(2) + "\n";
}

const std::vector<std::string>& recordFileNames() {
  static const std::vector<std::string> names = {
      "summary.json",  // first: without it the folder holds no complete record
      "config.yaml", "metrics.csv", "trajectory.csv", "collisions.csv", "decisions.csv",
      "timing.json", "measured_map.fsmap", "measured_surface.ply", "predicted_map.ply",
      "snapshot_explorable.png", "snapshot_scene.png", "snapshot_measured.png",
      "snapshot_predicted.png", "replay_voxels.bin"};
  return names;
}

void prepareRecordFolder(const std::filesystem::path& dir, bool replace, const std::string& option) {
  namespace fs = std::filesystem;
  const std::string where = option + ": " + dir.string();
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::invalid_argument(where + " exists and is not a folder");
  }
  if (!replace) {
    for (const std::string& name : recordFileNames()) {
      if (fs::exists(dir / name, ec)) {
        throw std::invalid_argument(where + " already holds a record (" + name +
                                    "); pass --force to replace it, or choose another folder");
      }
    }
  }
  try {
    ensureDirectory(dir);
    // A probe written and removed now, not an hour of simulation that cannot be saved.
    writeFileAtomic(dir / ".foresight-write-probe", "");
    fs::remove(dir / ".foresight-write-probe");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(where + " cannot take the record: " + e.what());
  }
}

void Episode::writeRecord(const std::filesystem::path& dir, const EpisodeResult& r,
                          bool maps) const {
  const State& s = *s_;
  ensureDirectory(dir);
  for (const std::string& name : recordFileNames()) std::filesystem::remove(dir / name);
  writeFileAtomic(dir / "config.yaml", configToYaml(config_));
  std::ostringstream m;
  m << "time_s,map," << io::metricsCsvColumns() << '\n';
  for (const EpisodeSample& e : r.samples) {
    m << fixed(e.time_s, 3) << ',' << e.map << ',' << io::metricsCsvFields(e.metrics) << '\n';
  }
  writeFileAtomic(dir / "metrics.csv", m.str());
  std::ostringstream tr;
  tr << "time_s,x_m,y_m,z_m,yaw_rad,vx_m_s,vy_m_s,vz_m_s,ref_x_m,ref_y_m,ref_z_m,ref_yaw_rad\n";
  for (const TrajectorySample& p : r.trajectory) {
    tr << fixed(p.time_s, 3) << ',' << fixed(p.position_W.x()) << ',' << fixed(p.position_W.y()) << ','
       << fixed(p.position_W.z()) << ',' << fixed(p.yaw_rad) << ',' << fixed(p.velocity_W.x()) << ','
       << fixed(p.velocity_W.y()) << ',' << fixed(p.velocity_W.z()) << ','
       << fixed(p.ref_position_W.x()) << ',' << fixed(p.ref_position_W.y()) << ','
       << fixed(p.ref_position_W.z()) << ',' << fixed(p.ref_yaw_rad) << '\n';
  }
  writeFileAtomic(dir / "trajectory.csv", tr.str());
  std::ostringstream co;
  co << "time_s,x_m,y_m,z_m,speed_m_s,object_id,class\n";
  for (const CollisionEvent& e : r.collisions) {
    co << fixed(e.time_s, 3) << ',' << fixed(e.position_W.x()) << ',' << fixed(e.position_W.y()) << ','
       << fixed(e.position_W.z()) << ',' << fixed(e.speed_mps) << ',' << e.object_id << ','
       << semanticClassName(e.semantic_class) << '\n';
  }
  writeFileAtomic(dir / "collisions.csv", co.str());
  std::ostringstream de;
  de << "time_s,kind,value,completion_share,conventional_choice,tree_nodes\n";
  for (const DecisionSample& d : r.decision_log) {
    de << fixed(d.time_s, 3) << ',' << decisionKindName(d.kind) << ',' << fixed(d.value) << ','
       << fixed(d.completion_share) << ',' << counterfactualName(d.conventional) << ','
       << d.tree_nodes << '\n';
  }
  writeFileAtomic(dir / "decisions.csv", de.str());
  nlohmann::ordered_json t = {{"wall_time_s", r.timing.total},
                              {"real_time_factor", r.sim_time_s / std::max(1e-9, r.timing.total)},
                              {"render_s", r.timing.render},
                              {"tsdf_s", r.timing.tsdf},
                              {"ssc_s", r.timing.ssc},
                              {"fusion_s", r.timing.fusion},
                              {"planning_s", r.timing.planning},
                              {"evaluation_s", r.timing.evaluation},
                              {"physics_s", r.timing.physics}};
  writeFileAtomic(dir / "timing.json", t.dump(2) + "\n");
  if (maps) {
    writeTsdfMapFile(dir / "measured_map.fsmap", *s.measured);
    writeColoredMeshPly(dir / "measured_surface.ply", extractSurfaceMesh(*s.measured));
    if (s.predicted) writePredictedMapPly(dir / "predicted_map.ply", *s.predicted);
    writeFileAtomic(dir / "replay_voxels.bin",
                    serializeReplayVoxels(collectReplayVoxels(*s.measured, s.predicted.get(),
                                                              *s.observation_times, r.sim_time_s)));
  }
  // Snapshots with the flown path.
  OffscreenRenderer renderer;
  const int width = config_.snapshot.top_down_width_px;
  const RenderView view = RenderView::topDown(s.scene.bounds, width);
  std::vector<Vec3d> path;
  for (const TrajectorySample& p : r.trajectory) path.push_back(p.position_W);
  auto save = [&](const std::string& name, RenderedImage img) {
    drawPathTopDown(view, path, {20, 20, 20}, &img.color);
    writePng(dir / name, img.color);
  };
  const double cut = 2.2;
  {
    const RenderedImage scene = renderSceneTopDown(renderer, s.scene, width);
    // The scene with its explorable space tinted (thesis Fig. 4.3–4.5), without the path.
    RenderedImage explorable = scene;
    tintExplorableTopDown(view, s.gt, {40, 110, 230}, 0.35, &explorable.color);
    writePng(dir / "snapshot_explorable.png", explorable.color);
    save("snapshot_scene.png", scene);
  }
  save("snapshot_measured.png",
       renderVoxelMapTopDown(renderer, *s.measured, s.gt.occupancy.box,
                             config_.ground_truth.voxel_size_m, s.scene.bounds, width, cut,
                             VoxelColoring::kHeight));
  if (s.predicted) {
    save("snapshot_predicted.png",
         renderVoxelMapTopDown(renderer, *s.predicted, s.gt.occupancy.box,
                               config_.ground_truth.voxel_size_m, s.scene.bounds, width, cut,
                               VoxelColoring::kClass));
  }
  // Last: a folder with summary.json holds a complete record (sweeps rely on it).
  writeFileAtomic(dir / "summary.json", episodeSummaryJson(config_, r, s.scene.name));
}

}  // namespace foresight
