#include "foresight/io/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "foresight/common/atomic_file.h"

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

DepthImage readDepthPng16(const std::filesystem::path& path, double metres_per_unit) {
  const cv::Mat m = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (m.empty()) throw std::invalid_argument(path.string() + ": not a readable PNG image");
  if (m.type() != CV_16UC1) {
    throw std::invalid_argument(path.string() +
                                ": expected a single-channel 16-bit depth image");
  }
  DepthImage depth(m.cols, m.rows);
  for (int v = 0; v < m.rows; ++v) {
    for (int u = 0; u < m.cols; ++u) {
      depth.at(u, v) = float(double(m.at<uint16_t>(v, u)) * metres_per_unit);
    }
  }
  return depth;
}

ColorImage readPng(const std::filesystem::path& path) {
  const cv::Mat m = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (m.empty()) throw std::invalid_argument(path.string() + ": not a readable PNG image");
  ColorImage image(m.cols, m.rows);
  for (int v = 0; v < m.rows; ++v) {
    for (int u = 0; u < m.cols; ++u) {
      const cv::Vec3b bgr = m.at<cv::Vec3b>(v, u);
      image.at(u, v) = Rgb{bgr[2], bgr[1], bgr[0]};
    }
  }
  return image;
}

}  // namespace foresight
