#pragma once
/// Text formatting shared by every record the tools write (metrics.csv columns, fixed-point numbers).
#include <cmath>
#include <cstdio>
#include <string>

#include "foresight/mapping/map_metrics.h"

namespace foresight::io {

/// Fixed-point with `digits` decimals; "nan" for NaN (undefined ratios stay visible).
inline std::string fixed(double v, int digits = 6) {
  if (std::isnan(v)) return "nan";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

/// The metric columns of every metrics.csv, and one row's values in that order.
inline const char* metricsCsvColumns() {
  return "coverage,precision_free,recall_occupied,recall_occupied_all,iou_occupied,miou,"
         "observed_fraction,tp_free,fp_free,tp_occupied,fp_occupied,unknown,explorable";
}
inline std::string metricsCsvFields(const MapMetrics& m) {
  return fixed(m.coverage) + ',' + fixed(m.precision_free) + ',' + fixed(m.recall_occupied) +
         ',' + fixed(m.recall_occupied_all) + ',' + fixed(m.iou_occupied) + ',' + fixed(m.miou) +
         ',' + fixed(m.observed_fraction) + ',' + std::to_string(m.tp_free) + ',' +
         std::to_string(m.fp_free) + ',' + std::to_string(m.tp_occupied) + ',' +
         std::to_string(m.fp_occupied) + ',' + std::to_string(m.unknown) + ',' +
         std::to_string(m.explorable);
}

}  // namespace foresight::io
