#pragma once
#include "foresight/pipeline/config.h"

namespace foresight::cli {
/// Runs the mapping benchmark on `frames` frames; the raycast reference on every
/// `reference_stride`-th frame (it is slow by design).
void benchMapping(const ForesightConfig& config, int frames, int reference_stride);
}  // namespace foresight::cli
