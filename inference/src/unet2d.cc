// One of the three translation units of Foresight's libraries that include libtorch: UNet2d's
// layers, its weight files and the SceneCompletionModel that wraps it.
#include <map>

#include "foresight/common/check.h"
#include "foresight/common/semantic_class.h"
#include "foresight/inference/ssc_grid_encoder.h"
#include "model_factories.h"
#include "palnet_module.h"
#include "unet2d_module.h"

namespace foresight {
namespace unet2d {
namespace {

namespace nn = torch::nn;

constexpr int64_t kHeights = kSscCoarseDims[1];

void addConv(nn::Sequential& seq, int64_t in, int64_t out, int64_t dilation = 1) {
  seq->push_back(nn::Conv2d(
      nn::Conv2dOptions(in, out, 3).padding(dilation).dilation(dilation).bias(false)));
  seq->push_back(nn::BatchNorm2d(out));
  seq->push_back(nn::ReLU());
}

torch::Tensor upsampleTo(const torch::Tensor& x, const torch::Tensor& like) {
  return nn::functional::interpolate(
      x, nn::functional::InterpolateFuncOptions()
             .size(std::vector<int64_t>{like.size(2), like.size(3)})
             .mode(torch::kBilinear)
             .align_corners(false));
}

}  // namespace

Unet2dImpl::Unet2dImpl(int64_t w) : width_(w) {
  const int64_t in = kInputFeatures * kHeights;
  addConv(enc1_, in, w);
  addConv(enc1_, w, w);
  addConv(enc2_, w, 2 * w);
  addConv(enc2_, 2 * w, 2 * w);
  addConv(enc3_, 2 * w, 3 * w);
  addConv(enc3_, 3 * w, 3 * w, 2);
  addConv(dec2_, 5 * w, 2 * w);
  addConv(dec2_, 2 * w, 2 * w);
  addConv(dec1_, 3 * w, w);
  addConv(dec1_, w, w);
  register_module("enc1", enc1_);
  register_module("enc2", enc2_);
  register_module("enc3", enc3_);
  register_module("dec2", dec2_);
  register_module("dec1", dec1_);
  head_ = register_module(
      "head", nn::Conv2d(nn::Conv2dOptions(w, int64_t(kNumSemanticClasses) * kHeights, 1)));
}

torch::Tensor Unet2dImpl::forward(const torch::Tensor& x) {
  namespace F = torch::nn::functional;
  const torch::Tensor e1 = enc1_->forward(x);
  const torch::Tensor e2 = enc2_->forward(F::max_pool2d(e1, F::MaxPool2dFuncOptions(2)));
  const torch::Tensor e3 = enc3_->forward(F::max_pool2d(e2, F::MaxPool2dFuncOptions(2)));
  const torch::Tensor d2 = dec2_->forward(torch::cat({upsampleTo(e3, e2), e2}, 1));
  const torch::Tensor d1 = dec1_->forward(torch::cat({upsampleTo(d2, e1), e1}, 1));
  return head_->forward(d1);
}

torch::Tensor gridFeatures(const torch::Tensor& codes) {
  FORESIGHT_CHECK(codes.dim() == 4 && codes.size(1) == kSscCoarseDims[0] &&
                      codes.size(2) == kSscCoarseDims[1] && codes.size(3) == kSscCoarseDims[2],
                  "grid codes must be [N, 60, 36, 60]");
  const torch::Tensor c = codes.to(torch::kFloat32);
  const torch::Tensor surface = (codes == int64_t(kGridSurface)).to(torch::kFloat32);
  const torch::Tensor seen = (codes != int64_t(kGridUnseen)).to(torch::kFloat32);
  const torch::Tensor distance =
      torch::where(codes >= 2, (c - 2.0) * (2.0 / 253.0) - 1.0, torch::zeros_like(c));
  const int64_t n = codes.size(0);
  return torch::stack({surface, seen, distance}, 1)             // [N, 3, a, b, c]
      .permute({0, 1, 3, 2, 4})                                  // [N, 3, b, a, c]
      .reshape({n, kInputFeatures * kHeights, kSscCoarseDims[0], kSscCoarseDims[2]});
}

torch::Tensor logitsToVolume(const torch::Tensor& y) {
  const int64_t n = y.size(0);
  return y.view({n, kNumSemanticClasses, kHeights, kSscCoarseDims[0], kSscCoarseDims[2]})
      .permute({0, 1, 3, 2, 4});
}

torch::Tensor codesTensor(const std::vector<uint8_t>& grid) {
  FORESIGHT_CHECK(int64_t(grid.size()) == kSscCoarseCount,
                  "UNet2d needs the grid encoding (kSscCoarseCount bytes)");
  return torch::from_blob(const_cast<uint8_t*>(grid.data()),
                          {1, kSscCoarseDims[0], kSscCoarseDims[1], kSscCoarseDims[2]},
                          torch::kUInt8);
}

std::string weightBytes(Unet2d& net) {
  c10::Dict<std::string, at::Tensor> dict;
  for (const auto& p : net->named_parameters()) dict.insert(p.key(), p.value().detach().clone());
  for (const auto& b : net->named_buffers()) {
    if (b.value().scalar_type() != torch::kFloat32) continue;  // num_batches_tracked
    dict.insert(b.key(), b.value().detach().clone());
  }
  dict.insert("foresight.meta",
              torch::tensor({kArchitectureVersion, int64_t(kSscGridEncodingVersion), net->width()},
                            torch::kInt64));
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(dict));
  return std::string(bytes.begin(), bytes.end());
}

Unet2d loadWeights(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::map<std::string, at::Tensor> given = palnet::readTensorMap(file);
  const auto meta = given.find("foresight.meta");
  if (meta == given.end() || meta->second.scalar_type() != torch::kInt64 ||
      meta->second.numel() != 3) {
    throw std::invalid_argument(f + ": no 'foresight.meta' int64 [3] tensor (not a UNet2d file)");
  }
  const int64_t arch = meta->second[0].item<int64_t>();
  const int64_t encoding = meta->second[1].item<int64_t>();
  const int64_t width = meta->second[2].item<int64_t>();
  if (arch != kArchitectureVersion) {
    throw std::invalid_argument(f + ": UNet2d architecture version " + std::to_string(arch) +
                                ", this build has version " +
                                std::to_string(kArchitectureVersion));
  }
  if (encoding != kSscGridEncodingVersion) {
    throw std::invalid_argument(f + ": trained on grid encoding version " +
                                std::to_string(encoding) + ", this build encodes version " +
                                std::to_string(kSscGridEncodingVersion));
  }
  if (width < 4 || width > 512) {
    throw std::invalid_argument(f + ": width " + std::to_string(width) + " outside [4, 512]");
  }
  given.erase(meta);
  Unet2d net(width);
  std::vector<std::pair<std::string, at::Tensor>> targets;
  for (const auto& p : net->named_parameters()) targets.emplace_back(p.key(), p.value());
  for (const auto& b : net->named_buffers()) {
    if (b.value().scalar_type() == torch::kFloat32) targets.emplace_back(b.key(), b.value());
  }
  palnet::copyTensorsStrictly(given, targets, file, "UNet2d (width " + std::to_string(width) + ")");
  return net;
}

}  // namespace unet2d

namespace {

class Unet2dModel final : public SceneCompletionModel {
 public:
  Unet2dModel(const std::filesystem::path& weights, int threads)
      : net_(unet2d::loadWeights(weights)), threads_(threads) {
    net_->eval();
  }
  std::string name() const override { return "unet2d"; }
  SscInputKind inputKind() const override { return SscInputKind::kCoarseGrid; }

  std::vector<float> predictLogits(const SscInput& in) override {
    torch::set_num_threads(threads_);
    torch::InferenceMode guard;
    const torch::Tensor codes = unet2d::codesTensor(in.grid);  // a view: `in` outlives it
    const torch::Tensor y =
        unet2d::logitsToVolume(net_->forward(unet2d::gridFeatures(codes))).contiguous();
    const float* p = y.data_ptr<float>();
    return std::vector<float>(p, p + y.numel());
  }

 private:
  unet2d::Unet2d net_;
  int threads_;
};

}  // namespace

namespace internal {

std::unique_ptr<SceneCompletionModel> makeUnet2dModel(const SceneCompletionModelConfig& config) {
  return std::make_unique<Unet2dModel>(config.weights, config.num_threads);
}

}  // namespace internal
}  // namespace foresight
