#include "foresight/pipeline/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "foresight/pipeline/atomic_file.h"

namespace foresight {
namespace {

void writeMat(const std::filesystem::path& path, const cv::Mat& m) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", m, buf)) throw std::runtime_error(path.string() + ": PNG encoding failed");
  writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

}  // namespace

void writePng(const std::filesystem::path& path, const ColorImage& image) {
  cv::Mat m(image.height, image.width, CV_8UC3);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const Rgb c = image.at(u, v);
      m.at<cv::Vec3b>(v, u) = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  writeMat(path, m);
}

ColorImage colorizeDepth(const DepthImage& depth, double max_depth_m) {
  cv::Mat gray(depth.height, depth.width, CV_8UC1);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const double d = depth.at(u, v);
      gray.at<uint8_t>(v, u) = uint8_t(std::clamp(d / max_depth_m, 0.0, 1.0) * 255.0);
    }
  }
  cv::Mat colored;
  cv::applyColorMap(gray, colored, cv::COLORMAP_TURBO);
  ColorImage out(depth.width, depth.height);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const cv::Vec3b c = colored.at<cv::Vec3b>(v, u);
      out.at(u, v) = depth.at(u, v) > 0 ? Rgb{c[2], c[1], c[0]} : Rgb{0, 0, 0};
    }
  }
  return out;
}

ColorImage colorizeLabels(const LabelImage& labels) {
  ColorImage out(labels.width, labels.height);
  for (size_t i = 0; i < labels.size(); ++i) {
    const uint8_t l = labels.data[i];
    out.data[i] = l < kNumSemanticClasses ? semanticClassColor(SemanticClass(l)) : Rgb{0, 0, 0};
  }
  return out;
}

void writeDepthPng16(const std::filesystem::path& path, const DepthImage& depth) {
  cv::Mat m(depth.height, depth.width, CV_16UC1);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      m.at<uint16_t>(v, u) = uint16_t(std::clamp(depth.at(u, v) * 1000.0 + 0.5, 0.0, 65535.0));
    }
  }
  writeMat(path, m);
}

}  // namespace foresight
