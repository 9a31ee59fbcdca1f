// One of the three translation units of Foresight's libraries that include libtorch (PLATFORM.md
// pitfall 4; the others are unet2d.cc and ssc_training.cc): PALNet's modules, its weight loader
// and the SceneCompletionModel that wraps it.
#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "foresight/common/check.h"
#include "foresight/common/semantic_class.h"
#include "foresight/inference/scene_completion_model.h"
#include "model_factories.h"
#include "palnet_module.h"
#include "weight_archive.h"

namespace foresight {
namespace palnet {
namespace {

namespace nn = torch::nn;

nn::Conv3d conv3d(int in, int out, int k, int stride = 1, int pad = 0, int dil = 1,
                  bool bias = true) {
  return nn::Conv3d(
      nn::Conv3dOptions(in, out, k).stride(stride).padding(pad).dilation(dil).bias(bias));
}

// B(x, m, s): 1×1 (stride s) → ReLU → 3×3×3 → ReLU → 1×1; names 0, 2, 4 as in the weights.
nn::Sequential bottleneck(int in, int mid, int out, int stride) {
  return nn::Sequential(conv3d(in, mid, 1, stride), nn::ReLU(), conv3d(mid, mid, 3, 1, 1),
                        nn::ReLU(), conv3d(mid, out, 1));
}

// D(x, m): 1×1 → ReLU → 3×3×3 d2 → 3×3×3 d2 → ReLU → 1×1; names 0, 2, 3, 5 (no ReLU between
// the two dilated convolutions).
nn::Sequential dilated(int in, int mid, int out) {
  return nn::Sequential(conv3d(in, mid, 1), nn::ReLU(), conv3d(mid, mid, 3, 1, 2, 2),
                        conv3d(mid, mid, 3, 1, 2, 2), nn::ReLU(), conv3d(mid, out, 1));
}

std::string shapeOf(const at::Tensor& t) {
  std::ostringstream s;
  s << t.sizes();
  return s.str();
}

}  // namespace

PalnetImpl::PalnetImpl() {
  conv2d_depth_ = register_module(
      "conv2d_depth", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(1, 6, 3).padding(1)), nn::ReLU()));
  res_depth_ = register_module(
      "res_depth",
      nn::Sequential(nn::Conv2d(nn::Conv2dOptions(6, 3, 1)), nn::ReLU(),
                     nn::Conv2d(nn::Conv2dOptions(3, 3, 3).padding(1)), nn::ReLU(),
                     nn::Conv2d(nn::Conv2dOptions(3, 6, 1))));
  pool1_ = register_module("pool1", conv3d(6, 8, 7, 2, 3));
  reduction2_1_ = register_module("reduction2_1", conv3d(8, 16, 1, 1, 0, 1, false));
  conv2_1_ = register_module("conv2_1", bottleneck(8, 8, 16, 1));
  pool2_ = register_module("pool2", conv3d(1, 8, 7, 2, 3));
  reduction2_2_ = register_module("reduction2_2", conv3d(8, 16, 1, 1, 0, 1, false));
  conv2_2_ = register_module("conv2_2", bottleneck(8, 8, 16, 1));
  reduction3_1_ = register_module("reduction3_1", conv3d(16, 32, 1, 2, 0, 1, false));
  conv3_1_ = register_module("conv3_1", bottleneck(16, 8, 32, 2));
  reduction3_2_ = register_module("reduction3_2", conv3d(16, 32, 1, 2, 0, 1, false));
  conv3_2_ = register_module("conv3_2", bottleneck(16, 8, 32, 2));
  conv3_3_ = register_module("conv3_3", bottleneck(64, 32, 64, 1));
  conv3_5_ = register_module("conv3_5", dilated(64, 32, 64));
  conv3_7_ = register_module("conv3_7", dilated(64, 32, 64));
  conv4_1_ = register_module("conv4_1", conv3d(256, 128, 1));
  conv4_2_ = register_module("conv4_2", conv3d(128, 128, 1));
  fc12_ = register_module("fc12", conv3d(128, kNumSemanticClasses, 1));
}

torch::Tensor PalnetImpl::forward(const torch::Tensor& depth, const torch::Tensor& tsdf,
                                  const torch::Tensor& position) {
  using torch::relu;
  // 2-D depth branch.
  const torch::Tensor a = conv2d_depth_->forward(depth);
  const torch::Tensor f2 = relu(res_depth_->forward(a) + a);
  // 2-D → 3-D: max of the features of the pixels that fall in each voxel, 0 where none.
  const int64_t channels = f2.size(1);
  const int64_t pixels = f2.size(2) * f2.size(3);
  const int64_t voxels = kSscFineCount;
  const torch::Tensor index = position.reshape({1, 1, pixels}).expand({1, channels, pixels});
  const torch::Tensor volume =
      torch::zeros({1, channels, voxels}, f2.options())
          .scatter_reduce(2, index, f2.reshape({1, channels, pixels}), "amax",
                          /*include_self=*/true);
  const torch::Tensor v5 =
      volume.view({1, channels, kSscFineDims[2], kSscFineDims[1], kSscFineDims[0]})
          .permute({0, 1, 4, 3, 2});
  // 3-D depth and TSDF branches.
  const torch::Tensor d1 = relu(pool1_->forward(v5));
  const torch::Tensor d2 = relu(reduction2_1_->forward(d1) + conv2_1_->forward(d1));
  const torch::Tensor d3 = relu(reduction3_1_->forward(d2) + conv3_1_->forward(d2));
  const torch::Tensor t1 = relu(pool2_->forward(tsdf));
  const torch::Tensor t2 = relu(reduction2_2_->forward(t1) + conv2_2_->forward(t1));
  const torch::Tensor t3 = relu(reduction3_2_->forward(t2) + conv3_2_->forward(t2));
  // Trunk at 1/4 resolution.
  const torch::Tensor x3 = torch::cat({d3, t3}, 1);
  const torch::Tensor x4 = relu(conv3_3_->forward(x3) + x3);
  const torch::Tensor x5 = relu(conv3_5_->forward(x4) + x4);
  const torch::Tensor x6 = relu(conv3_7_->forward(x5) + x5);
  torch::Tensor h = torch::cat({x3, x4, x5, x6}, 1);
  h = relu(conv4_1_->forward(h));
  h = relu(conv4_2_->forward(h));
  return fc12_->forward(h);
}

c10::Dict<c10::IValue, c10::IValue> readTensorDict(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw std::invalid_argument(file.string() + ": is a folder, expected a weight file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open the weight file");
  std::vector<char> bytes;
  try {
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {
    throw std::invalid_argument(file.string() + ": cannot read the weight file (" + e.what() + ")");
  }
  verifyZipArchive(std::string_view(bytes.data(), bytes.size()), file.string());
  c10::IValue value;
  try {
    value = torch::pickle_load(bytes);
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    throw std::invalid_argument(file.string() +
                                ": not a readable torch weight file (pickle_load: " + what + ")");
  }
  if (!value.isGenericDict()) {
    throw std::invalid_argument(file.string() + ": expected a dict {name: tensor}, found " +
                                value.tagKind());
  }
  return value.toGenericDict();
}

std::map<std::string, at::Tensor> readTensorMap(const std::filesystem::path& file) {
  std::map<std::string, at::Tensor> given;
  for (const auto& e : readTensorDict(file)) {
    if (!e.key().isString() || !e.value().isTensor()) {
      throw std::invalid_argument(file.string() + ": every entry must map a name to a tensor");
    }
    given.emplace(e.key().toStringRef(), e.value().toTensor());
  }
  return given;
}

void copyTensorsStrictly(const std::map<std::string, at::Tensor>& given,
                         const std::vector<std::pair<std::string, at::Tensor>>& targets,
                         const std::filesystem::path& file, const std::string& network) {
  const std::string f = file.string();
  torch::NoGradGuard no_grad;
  std::set<std::string> expected;
  for (const auto& [name, target] : targets) {
    expected.insert(name);
    const auto it = given.find(name);
    if (it == given.end()) {
      throw std::invalid_argument(f + ": missing tensor '" + name + "' (" + network + " has " +
                                  std::to_string(targets.size()) + " tensors)");
    }
    if (it->second.scalar_type() != torch::kFloat32) {
      throw std::invalid_argument(f + ": tensor '" + name + "' is " +
                                  std::string(c10::toString(it->second.scalar_type())) +
                                  ", expected float32");
    }
    if (it->second.sizes() != target.sizes()) {
      throw std::invalid_argument(f + ": tensor '" + name + "' has shape " + shapeOf(it->second) +
                                  ", " + network + " expects " + shapeOf(target));
    }
    if (!torch::isfinite(it->second).all().item<bool>()) {
      const int64_t bad = (~torch::isfinite(it->second)).sum().item<int64_t>();
      throw std::invalid_argument(f + ": tensor '" + name + "' holds " + std::to_string(bad) +
                                  " non-finite values (NaN or infinity)");
    }
    at::Tensor t = target;  // shares storage with the module's tensor
    t.copy_(it->second);
  }
  for (const auto& [name, tensor] : given) {
    if (!expected.count(name)) {
      throw std::invalid_argument(f + ": unexpected tensor '" + name + "' " + shapeOf(tensor) +
                                  " (not a " + network + " parameter)");
    }
  }
}

void loadWeights(Palnet& net, const std::filesystem::path& file) {
  std::vector<std::pair<std::string, at::Tensor>> targets;
  for (const auto& p : net->named_parameters()) targets.emplace_back(p.key(), p.value());
  copyTensorsStrictly(readTensorMap(file), targets, file, "PALNet");
}

std::array<torch::Tensor, 3> inputTensors(const SscInput& in) {
  FORESIGHT_CHECK(int64_t(in.tsdf.size()) == kSscFineCount, "TSDF volume has the wrong size");
  FORESIGHT_CHECK(in.depth.size() == size_t(in.width) * size_t(in.height) &&
                      in.position.size() == in.depth.size(),
                  "depth and position sizes differ");
  return {torch::from_blob(const_cast<float*>(in.depth.data()), {1, 1, in.height, in.width},
                           torch::kFloat32),
          torch::from_blob(const_cast<float*>(in.tsdf.data()),
                           {1, 1, kSscFineDims[0], kSscFineDims[1], kSscFineDims[2]},
                           torch::kFloat32),
          torch::from_blob(const_cast<int64_t*>(in.position.data()),
                           {1, int64_t(in.position.size())}, torch::kInt64)};
}

std::string weightBytes(Palnet& net) {
  c10::Dict<std::string, at::Tensor> dict;
  for (const auto& p : net->named_parameters()) dict.insert(p.key(), p.value().detach().clone());
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(dict));
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace palnet

namespace {

class PalnetModel final : public SceneCompletionModel {
 public:
  PalnetModel(const std::filesystem::path& weights, int threads) : threads_(threads) {
    palnet::loadWeights(net_, weights);
    net_->eval();
  }
  std::string name() const override { return "palnet"; }
  SscInputKind inputKind() const override { return SscInputKind::kFineTsdf; }

  std::vector<float> predictLogits(const SscInput& in) override {
    torch::set_num_threads(threads_);
    torch::InferenceMode guard;
    const auto [depth, tsdf, position] = palnet::inputTensors(in);  // views: `in` outlives them
    const torch::Tensor y = net_->forward(depth, tsdf, position).contiguous();
    const float* p = y.data_ptr<float>();
    return std::vector<float>(p, p + y.numel());
  }

 private:
  palnet::Palnet net_;
  int threads_;
};

}  // namespace

namespace internal {

std::unique_ptr<SceneCompletionModel> makePalnetModel(const SceneCompletionModelConfig& config) {
  return std::make_unique<PalnetModel>(config.weights, config.num_threads);
}

}  // namespace internal
}  // namespace foresight
