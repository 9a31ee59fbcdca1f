#include "foresight/studies/fusion_study.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "foresight/common/atomic_file.h"
#include "foresight/io/image_io.h"
#include "foresight/io/map_snapshot.h"
#include "foresight/io/plot.h"
#include "foresight/io/scene_io.h"
#include "foresight/pipeline/perception.h"
#include "foresight/pipeline/rate_schedule.h"
#include "foresight/pipeline/ssc_setup.h"
#include "foresight/io/record_text.h"
#include "foresight/render/scene_snapshot.h"
#include "foresight/sim/simulator.h"

namespace foresight {
namespace {

using io::fixed;
using io::metricsCsvColumns;
using io::metricsCsvFields;

const std::vector<MapViewKind> kPredictedViews = {MapViewKind::kPredicted, MapViewKind::kHierarchical,
                                                  MapViewKind::kHierarchical2};

void metricsCsvRow(std::ostringstream& f, const FusionStudyRow& r, const char* subset,
                   const MapMetrics& m) {
  f << fixed(r.time_s, 2) << ',' << r.strategy << ',' << r.view << ',' << subset << ','
    << metricsCsvFields(m) << '\n';
}

}  // namespace

FusionStudySummary runFusionStudy(const FusionStudySpec& spec, const std::filesystem::path& out,
                                  const std::function<void(const std::string&)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  ForesightConfig cfg = spec.config;
  cfg.simulator.collision_policy = CollisionPolicy::kContinue;
  cfg.validate();
  if (!cfg.ssc.network.enabled()) {
    throw std::invalid_argument("fusion-study: needs a scene-completion model (ssc.model)");
  }
  if (spec.strategies.empty()) throw std::invalid_argument("fusion-study: no strategies");
  if (!(spec.sample_period_s > 0)) throw std::invalid_argument("fusion-study: sample period <= 0");
  std::unique_ptr<SscPredictor> predictor = makeSscPredictor(cfg);

  const Scene scene = resolveScene(cfg.scene);
  const GroundTruth gt = computeGroundTruth(scene, cfg.ground_truth);
  const ScriptedTour tour(scene, gt, spec.tour);
  const double voxel = cfg.ground_truth.voxel_size_m;
  TsdfMap measured(cfg.mapping.mapConfig(voxel));
  std::vector<std::unique_ptr<PredictedMap>> predicted;
  std::vector<PredictedMap*> fused;
  for (FusionStrategyKind k : spec.strategies) {
    FusionConfig f = cfg.fusion;
    f.strategy = k;
    predicted.push_back(std::make_unique<PredictedMap>(voxel, f));
    fused.push_back(predicted.back().get());
  }
  Perception perception(scene, cfg, &measured, predictor.get(), fused);
  Simulator sim(scene, cfg.simulator, scene.T_W_start);
  sim.setReference([&tour](double t) { return tour.at(t); });

  FusionStudySummary s;
  s.visited_rooms = tour.visitedRooms();
  s.skipped_rooms = tour.skippedRooms();
  s.path_length_m = tour.pathLengthM();
  double end = tour.duration() + 2.0;  // settle at the last point
  if (spec.max_duration_s > 0) end = std::min(end, spec.max_duration_s);
  const double camera_dt = 1.0 / cfg.camera.rate_hz;
  RateSchedule sample_schedule(spec.sample_period_s, spec.sample_period_s);
  std::vector<Vec3d> path;
  auto sample = [&](double t) {
    auto excluded = [&](const Vec3i& v) { return measured.state(v) != VoxelState::kUnknown; };
    // Scored with the ground truth's occupied rule for the measured map (MeasuredRule::kScoring).
    const MapView measured_view(MapViewKind::kMeasured, &measured, nullptr,
                                cfg.fusion.confidence_threshold, MeasuredRule::kScoring);
    FusionStudyRow m{t, "-", "measured", computeMapMetrics(measured_view, gt), {}};
    m.excluding_measured = computeMapMetrics(measured_view, gt, excluded);
    std::ostringstream line;
    line << "t " << fixed(t, 0) << " s: measured coverage " << fixed(m.all.coverage, 3);
    s.rows.push_back(m);
    for (size_t k = 0; k < predicted.size(); ++k) {
      for (MapViewKind v : kPredictedViews) {
        const MapView view(v, &measured, predicted[k].get(), cfg.fusion.confidence_threshold,
                           MeasuredRule::kScoring);
        FusionStudyRow r{t, fusionStrategyName(spec.strategies[k]), mapViewName(v),
                         computeMapMetrics(view, gt), {}};
        r.excluding_measured = computeMapMetrics(view, gt, excluded);
        if (v == MapViewKind::kPredicted) line << ", " << r.strategy << " IoU " << fixed(r.all.iou_occupied, 3);
        s.rows.push_back(std::move(r));
      }
    }
    if (progress) progress(line.str());
  };
  for (int64_t k = 0;; ++k) {
    const double t = k * camera_dt;
    if (t > end + 1e-9) break;
    sim.advanceTo(t);
    const Transform T_W_B = sim.T_W_B();
    path.push_back(T_W_B.translation());
    perception.step(T_W_B, t, k);
    ++s.frames;
    if (sample_schedule.due(t)) sample(t);
  }
  s.ssc_runs = perception.sscRuns();
  s.duration_s = sim.time();
  if (s.rows.empty() || s.rows.back().time_s < s.duration_s - 1e-9) sample(s.duration_s);
  s.collisions = int(sim.collisions().size());

  // ---- Outputs.
  ensureDirectory(out);
  writeFileAtomic(out / "config.yaml", configToYaml(cfg));
  std::ostringstream csv;
  csv << "time_s,strategy,view,subset," << metricsCsvColumns() << '\n';
  for (const FusionStudyRow& r : s.rows) {
    metricsCsvRow(csv, r, "all", r.all);
    metricsCsvRow(csv, r, "excluding_measured", r.excluding_measured);
  }
  writeFileAtomic(out / "metrics.csv", csv.str());
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::ostringstream md;
  md << "# Fusion study: scene '" << scene.name << "'\n\n"
     << "Tour " << fixed(s.duration_s, 1) << " s simulated, " << fixed(s.path_length_m, 1) << " m, "
     << s.frames << " frames, " << s.ssc_runs << " scene completions (" << predictor->model().name()
     << "), " << s.collisions << " collisions; rooms visited " << s.visited_rooms.size()
     << ", skipped " << s.skipped_rooms.size() << ".\n\n"
     << formatFusionStudyTable(s);
  writeFileAtomic(out / "summary.md", md.str());

  // Plot: per strategy over time.
  auto seriesOf = [&](const std::string& strategy, const std::string& view, bool excl,
                      double MapMetrics::*field) {
    PlotSeries ps;
    ps.label = strategy == "-" ? view : strategy + " " + view;
    for (const FusionStudyRow& r : s.rows) {
      if (r.strategy != strategy || r.view != view) continue;
      ps.x.push_back(r.time_s);
      ps.y.push_back((excl ? r.excluding_measured : r.all).*field);
    }
    return ps;
  };
  std::vector<PlotPanel> panels(4);
  panels[0] = {"IoU of occupied, predicted map", "time [s]", "IoU", {}, 0, 1, {}};
  panels[1] = {"precision of free, predicted map", "time [s]", "precision", {}, 0, 1, {}};
  panels[2] = {"coverage: measured vs hierarchical", "time [s]", "coverage", {}, 0, 1, {}};
  panels[3] = {"IoU of occupied, excluding measured voxels", "time [s]", "IoU", {}, 0, 1, {}};
  panels[2].series.push_back(seriesOf("-", "measured", false, &MapMetrics::coverage));
  for (FusionStrategyKind k : spec.strategies) {
    const std::string n = fusionStrategyName(k);
    panels[0].series.push_back(seriesOf(n, "predicted", false, &MapMetrics::iou_occupied));
    panels[1].series.push_back(seriesOf(n, "predicted", false, &MapMetrics::precision_free));
    panels[2].series.push_back(seriesOf(n, "hierarchical", false, &MapMetrics::coverage));
    panels[3].series.push_back(seriesOf(n, "predicted", true, &MapMetrics::iou_occupied));
  }
  writePlotPng(out / "metrics.png", panels, 2, 1400, 1000);

  // Snapshots.
  OffscreenRenderer renderer;
  const int width = cfg.snapshot.top_down_width_px;
  const double cut = 2.2;  // below every generated ceiling (>= 2.5 m)
  const RenderView view = RenderView::topDown(scene.bounds, width);
  auto save = [&](const std::string& name, RenderedImage img) {
    drawPathTopDown(view, path, {20, 20, 20}, &img.color);
    writePng(out / name, img.color);
  };
  save("ground_truth.png", renderSceneTopDown(renderer, scene, width));
  save("measured.png", renderVoxelMapTopDown(renderer, measured, gt.occupancy.box, voxel,
                                             scene.bounds, width, cut, VoxelColoring::kHeight));
  for (size_t k = 0; k < predicted.size(); ++k) {
    save("predicted_" + fusionStrategyName(spec.strategies[k]) + ".png",
         renderVoxelMapTopDown(renderer, *predicted[k], gt.occupancy.box, voxel, scene.bounds,
                               width, cut, VoxelColoring::kClass));
  }
  return s;
}

std::string formatFusionStudyTable(const FusionStudySummary& s) {
  if (s.rows.empty()) return "";
  const double t_end = s.rows.back().time_s;
  std::ostringstream md;
  md << "At t = " << fixed(t_end, 0) << " s (percent; nan = undefined):\n\n"
     << "| strategy | view | coverage | precision free | recall occupied | IoU occupied | mIoU | "
        "IoU excl. measured | precision free excl. measured |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const FusionStudyRow& r : s.rows) {
    if (r.time_s != t_end) continue;
    auto p = [](double v) { return std::isnan(v) ? std::string("nan") : fixed(100 * v, 1); };
    md << "| " << r.strategy << " | " << r.view << " | " << p(r.all.coverage) << " | "
       << p(r.all.precision_free) << " | " << p(r.all.recall_occupied) << " | "
       << p(r.all.iou_occupied) << " | " << p(r.all.miou) << " | "
       << p(r.excluding_measured.iou_occupied) << " | " << p(r.excluding_measured.precision_free)
       << " |\n";
  }
  return md.str();
}

}  // namespace foresight
