#pragma once
/// One perception step of DESIGN.md §1, written once for every loop that senses and maps (the
/// episode, the fusion study): camera frame → measured map (TSDF) → scene completion at its
/// simulated rate → fusion into the predicted map(s).
#include <cstdint>
#include <memory>
#include <vector>

#include "foresight/common/image.h"
#include "foresight/common/types.h"
#include "foresight/inference/ssc_predictor.h"
#include "foresight/mapping/predicted_map.h"
#include "foresight/mapping/tsdf_integrator.h"
#include "foresight/mapping/tsdf_map.h"
#include "foresight/pipeline/config.h"
#include "foresight/pipeline/rate_schedule.h"
#include "foresight/scenes/scene.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight {

/// Wall-clock seconds per component (never part of a deterministic record).
struct PerceptionTiming {
  double render = 0, tsdf = 0, ssc = 0, fusion = 0;
};

class Perception {
 public:
  /// Builds the camera and the integrator from `config` (camera, mapping.integrator, ssc.rate_hz,
  /// seed). `predictor` is null without scene completion; otherwise each completion is fused into
  /// every map of `predicted` (one per fusion strategy in the fusion study). Maps and predictor
  /// are not owned and must outlive this object.
  Perception(const Scene& scene, const ForesightConfig& config, TsdfMap* measured,
             SscPredictor* predictor, std::vector<PredictedMap*> predicted);

  /// Frame `k` at simulated time `t_s` from the body pose `T_W_B`: renders it (noise seeded from
  /// the config seed and k), integrates it into the measured map, and runs and fuses the SSC
  /// model when its rate is due. Returns true when the model ran.
  bool step(const Transform& T_W_B, double t_s, int64_t k);

  /// The last frame rendered.
  const RgbdFrame& frame() const { return frame_; }
  const PerceptionTiming& timing() const { return timing_; }
  int sscRuns() const { return ssc_runs_; }

 private:
  Transform T_B_C_;
  uint64_t seed_;
  RgbdCamera camera_;
  ProjectiveTsdfIntegrator integrator_;
  TsdfMap* measured_;
  SscPredictor* predictor_;
  std::vector<PredictedMap*> predicted_;
  RateSchedule ssc_schedule_;
  FusionRegion fusion_region_;
  RgbdFrame frame_;
  PerceptionTiming timing_;
  int ssc_runs_ = 0;
};

}  // namespace foresight
