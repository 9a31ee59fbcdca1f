#pragma once
/// Line plots (with optional shaded bands) as PNG through gnuplot (the Debian package gnuplot-nox, installed by
/// scripts/setup.sh): data and script go to a temporary folder, the image is written atomically.
#include <filesystem>
#include <string>
#include <vector>

namespace foresight {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  ///< NaN values are gaps
  /// Optional band drawn under the line (e.g. a confidence interval): both empty or x-sized.
  std::vector<double> y_low, y_high;
  bool boxes = false;  ///< bars centred on x instead of a line
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  double y_min = 0.0, y_max = 0.0;  ///< y_min == y_max: automatic range
  /// Category names at x = 0, 1, … (for bar charts); empty: numeric x axis.
  std::vector<std::string> x_labels;
};

/// Draws `panels` on a grid of `columns` into one PNG. Throws std::runtime_error naming the
/// problem if gnuplot is missing or fails.
void writePlotPng(const std::filesystem::path& png, const std::vector<PlotPanel>& panels,
                  int columns, int width_px, int height_px);

}  // namespace foresight
