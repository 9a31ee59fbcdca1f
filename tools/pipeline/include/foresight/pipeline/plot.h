#pragma once
/// Line plots as PNG through gnuplot (the Debian package gnuplot-nox, installed by
/// scripts/setup.sh): data and script go to a temporary folder, the image is written atomically.
#include <filesystem>
#include <string>
#include <vector>

namespace foresight {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  ///< NaN values are gaps
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  double y_min = 0.0, y_max = 0.0;  ///< y_min == y_max: automatic range
};

/// Draws `panels` on a grid of `columns` into one PNG. Throws std::runtime_error naming the
/// problem if gnuplot is missing or fails.
void writePlotPng(const std::filesystem::path& png, const std::vector<PlotPanel>& panels,
                  int columns, int width_px, int height_px);

}  // namespace foresight
