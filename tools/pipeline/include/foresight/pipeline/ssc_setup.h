#pragma once
/// The composition root's one place that turns the `ssc` config into a predictor.
#include <memory>

#include "foresight/inference/ssc_predictor.h"
#include "foresight/pipeline/config.h"

namespace foresight {

/// The configured predictor, or nullptr when ssc.model is "none": then no weight file is read
/// (it need not exist) and libtorch never runs. Throws std::invalid_argument for a bad model.
std::unique_ptr<SscPredictor> makeSscPredictor(const ForesightConfig& config);

}  // namespace foresight
