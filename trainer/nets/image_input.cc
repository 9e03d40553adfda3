#include "trainer/nets/image_input.h"

#include <torch/nn/module.h>

#include "trainer/nets/actor_net.h"

namespace vpf::trainer {

torch::Tensor pixels_to_tensor(const uint8_t* pixels, int64_t n) {
  return torch::from_blob(const_cast<uint8_t*>(pixels), {n, kImageSidePx, kImageSidePx, kImageChannels}, torch::kUInt8)
      .clone();
}

torch::Tensor images_to_input(const torch::Tensor& pixels_nhwc, bool channels_last) {
  TORCH_CHECK(pixels_nhwc.dim() == 4 && pixels_nhwc.size(1) == kImageSidePx && pixels_nhwc.size(2) == kImageSidePx &&
                  pixels_nhwc.size(3) == kImageChannels,
              "images_to_input: expected [N, 64, 64, 3], got ", pixels_nhwc.sizes());
  // permute of contiguous NHWC is exactly an NCHW tensor with channels-last strides.
  torch::Tensor nchw = pixels_nhwc.permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0f);
  return channels_last ? nchw.contiguous(torch::MemoryFormat::ChannelsLast) : nchw.contiguous();
}

void set_channels_last(torch::nn::Module& module, bool channels_last) {
  torch::NoGradGuard no_grad;
  const auto format = channels_last ? torch::MemoryFormat::ChannelsLast : torch::MemoryFormat::Contiguous;
  for (auto& p : module.parameters())
    if (p.dim() == 4) p.set_data(p.data().contiguous(format));
}

}  // namespace vpf::trainer
