#pragma once
/// Row-major images and the RGB-D frame the camera produces.
#include <cstdint>
#include <vector>

#include "foresight/common/semantic_class.h"
#include "foresight/common/types.h"

namespace foresight {

template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> data;

  Image() = default;
  Image(int w, int h, T fill = T{}) : width(w), height(h), data(size_t(w) * size_t(h), fill) {}
  T& at(int u, int v) { return data[size_t(v) * size_t(width) + size_t(u)]; }
  const T& at(int u, int v) const { return data[size_t(v) * size_t(width) + size_t(u)]; }
  size_t size() const { return data.size(); }
};

/// Planar depth (camera-frame z) in metres; 0 marks an invalid pixel (no return, out of range
/// or dropped by the noise model). Never NaN when produced by the simulator.
using DepthImage = Image<float>;
using ColorImage = Image<Rgb>;
/// SemanticClass per pixel, kUnknownLabel where there is no return.
using LabelImage = Image<uint8_t>;
/// Scene object index per pixel, -1 where there is no return.
using ObjectIdImage = Image<int32_t>;

struct RgbdFrame {
  double time_s = 0.0;
  Transform T_W_C = Transform::Identity();  ///< camera (optical) to world
  DepthImage depth;
  ColorImage color;
  LabelImage labels;
  ObjectIdImage object_ids;
};

}  // namespace foresight
