#include "foresight/pipeline/perception.h"

#include <chrono>

namespace foresight {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

Perception::Perception(const Scene& scene, const ForesightConfig& config, TsdfMap* measured,
                       SscPredictor* predictor, std::vector<PredictedMap*> predicted)
    : T_B_C_(config.camera.T_B_C),
      seed_(config.seed),
      camera_(scene, config.camera),
      integrator_(config.mapping.integrator, config.camera.intrinsics),
      measured_(measured),
      predictor_(predictor),
      predicted_(std::move(predicted)),
      ssc_schedule_(1.0 / config.ssc.rate_hz),
      fusion_region_(config.fusion.region) {}

bool Perception::step(const Transform& T_W_B, double t_s, int64_t k) {
  auto t0 = Clock::now();
  // Depth and colour are what the loop reads (TSDF, encoders); labels and ids are not rendered.
  camera_.renderInto(T_W_B * T_B_C_, seed_, uint64_t(k), &frame_, TraceMode::kAuto,
                     RgbdChannels::kDepthColor);
  frame_.time_s = t_s;
  timing_.render += since(t0);
  t0 = Clock::now();
  integrator_.integrate(frame_, measured_);
  timing_.tsdf += since(t0);
  if (!predictor_ || !ssc_schedule_.due(t_s)) return false;
  t0 = Clock::now();
  const SscPrediction p = predictor_->predict(frame_);
  timing_.ssc += since(t0);
  t0 = Clock::now();
  const std::vector<VoxelPrediction> in = fusionInputs(p, frame_.T_W_C.translation(), fusion_region_);
  for (PredictedMap* map : predicted_) map->fuse(in);
  timing_.fusion += since(t0);
  ++ssc_runs_;
  return true;
}

}  // namespace foresight
