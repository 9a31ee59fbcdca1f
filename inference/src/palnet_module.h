#pragma once
/// PALNet (Li et al. 2019) as ethz-asl's SSC_PALNet defines it, in libtorch C++ modules:
/// shared/models/palnet_layers.md is the specification, parameter names included. Private to
/// inference/ (and its torch tests): nothing else sees libtorch.
#include <torch/torch.h>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "foresight/inference/ssc_encoder.h"

namespace foresight::palnet {

class PalnetImpl : public torch::nn::Module {
 public:
  PalnetImpl();

  /// depth [1,1,H,W] metres; tsdf [1,1,240,144,240] flipped TSDF in tensor order; position
  /// int64 [1,H·W] flat voxel index per pixel (0 where none). Returns logits [1,12,60,36,60].
  torch::Tensor forward(const torch::Tensor& depth, const torch::Tensor& tsdf,
                        const torch::Tensor& position);

 private:
  torch::nn::Sequential conv2d_depth_, res_depth_;
  torch::nn::Conv3d pool1_{nullptr}, reduction2_1_{nullptr}, reduction3_1_{nullptr};
  torch::nn::Sequential conv2_1_, conv3_1_;
  torch::nn::Conv3d pool2_{nullptr}, reduction2_2_{nullptr}, reduction3_2_{nullptr};
  torch::nn::Sequential conv2_2_, conv3_2_;
  torch::nn::Sequential conv3_3_, conv3_5_, conv3_7_;
  torch::nn::Conv3d conv4_1_{nullptr}, conv4_2_{nullptr}, fc12_{nullptr};
};
TORCH_MODULE(Palnet);

/// PALNet's three inputs as tensors viewing `in` (no copy; `in` must outlive them): depth
/// [1,1,H,W], flipped TSDF [1,1,240,144,240], pixel→voxel index int64 [1,H·W]. Checks the sizes.
std::array<torch::Tensor, 3> inputTensors(const SscInput& in);

/// Copies the tensors of a weight file (a pickled {name: tensor} dict, as in shared/models/)
/// into `net` with a strict check: a missing, extra, mis-shaped or non-float32 tensor throws
/// std::invalid_argument naming the file and the tensor.
void loadWeights(Palnet& net, const std::filesystem::path& file);

/// Every parameter as a pickled {name: tensor} dict, the layout of shared/models/ (so a file of
/// these bytes is what loadWeights and `ssc.model: palnet` read).
std::string weightBytes(Palnet& net);

/// Reads a pickled {name: tensor} dict; throws std::invalid_argument naming the file when it is
/// missing, unreadable or not such a dict.
c10::Dict<c10::IValue, c10::IValue> readTensorDict(const std::filesystem::path& file);

/// readTensorDict as a map; an entry that is not string → tensor throws naming the file.
std::map<std::string, at::Tensor> readTensorMap(const std::filesystem::path& file);

/// The strict loader both networks share: copies given[name] into every `targets` tensor; a
/// missing, non-float32 or mis-shaped tensor, or a given tensor no target takes, throws
/// std::invalid_argument naming `file`, the tensor and `network` (e.g. "PALNet").
void copyTensorsStrictly(const std::map<std::string, at::Tensor>& given,
                         const std::vector<std::pair<std::string, at::Tensor>>& targets,
                         const std::filesystem::path& file, const std::string& network);

}  // namespace foresight::palnet
