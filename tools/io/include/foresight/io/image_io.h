#pragma once
/// PNG output of frames and snapshots (OpenCV's codec), written atomically.
#include <filesystem>

#include "foresight/common/image.h"

namespace foresight {

void writePng(const std::filesystem::path& path, const ColorImage& image);
/// Depth in a perceptual colour map over [0, max_depth_m]; invalid (0) pixels black.
ColorImage colorizeDepth(const DepthImage& depth, double max_depth_m);
/// Labels in class colours; unknown black.
ColorImage colorizeLabels(const LabelImage& labels);
/// Depth as 16-bit PNG in millimetres (the usual RGB-D convention), 0 = invalid.
void writeDepthPng16(const std::filesystem::path& path, const DepthImage& depth);
/// Reads a single-channel 16-bit depth PNG; each unit is `metres_per_unit` (0 stays invalid).
/// Throws std::invalid_argument naming the file if it is not one.
DepthImage readDepthPng16(const std::filesystem::path& path, double metres_per_unit = 0.001);
/// Reads a colour (or grey) PNG as RGB; throws std::invalid_argument naming the file if it is not one.
ColorImage readPng(const std::filesystem::path& path);

}  // namespace foresight
