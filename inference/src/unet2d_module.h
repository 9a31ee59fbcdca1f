#pragma once
/// UNet2d, Foresight's real-time scene-completion network (DESIGN.md §9): a 2-D U-Net over the
/// 60 × 60 horizontal plane of the volume with the 36 height slices as channels (in the spirit
/// of LMSCNet). Private to inference/ (and its torch tests): nothing else sees libtorch.
///
///   input   3 features × 36 heights = 108 channels, 60 × 60   (surface, seen, signed distance)
///   enc1    2 × [3×3 conv, BN, ReLU] → w            60 × 60
///   enc2    max-pool, 2 × [conv, BN, ReLU] → 2w      30 × 30
///   enc3    max-pool, [conv] → 3w, [conv, dilation 2] → 3w   15 × 15
///   dec2    bilinear ×2, concat enc2, 2 × [conv] → 2w        30 × 30
///   dec1    bilinear ×2, concat enc1, 2 × [conv] → w         60 × 60
///   head    1×1 conv → 12 classes × 36 heights
#include <torch/torch.h>

#include <filesystem>
#include <vector>

namespace foresight::unet2d {

/// Bumped when the layers or their names change; weight files record it.
inline constexpr int64_t kArchitectureVersion = 1;
inline constexpr int64_t kInputFeatures = 3;

class Unet2dImpl : public torch::nn::Module {
 public:
  explicit Unet2dImpl(int64_t width);

  /// features [N, 108, 60, 60] (gridFeatures) → logits [N, 432, 60, 60].
  torch::Tensor forward(const torch::Tensor& features);
  int64_t width() const { return width_; }

 private:
  int64_t width_;
  torch::nn::Sequential enc1_, enc2_, enc3_, dec2_, dec1_;
  torch::nn::Conv2d head_{nullptr};
};
TORCH_MODULE(Unet2d);

/// One frame's grid code (kSscCoarseCount bytes, tensor order) as uint8 [1, 60, 36, 60], a view
/// of `grid` (no copy). Checks the size.
torch::Tensor codesTensor(const std::vector<uint8_t>& grid);
/// Grid codes uint8 [N, 60, 36, 60] (tensor order) → network input [N, 108, 60, 60].
torch::Tensor gridFeatures(const torch::Tensor& codes);
/// Network output [N, 432, 60, 60] → logits [N, 12, 60, 36, 60] (tensor order).
torch::Tensor logitsToVolume(const torch::Tensor& output);

/// Weight file: a pickled {name: tensor} dict of every parameter and batch-norm running
/// statistic, plus "foresight.meta" = int64 [architecture version, grid-encoding version,
/// width]: the bytes of a weight file.
std::string weightBytes(Unet2d& net);
/// Builds the network a weight file describes and loads it strictly: a missing, extra,
/// mis-shaped or non-float32 tensor, or another architecture or encoding version, throws
/// std::invalid_argument naming the file and the tensor.
Unet2d loadWeights(const std::filesystem::path& file);

}  // namespace foresight::unet2d
