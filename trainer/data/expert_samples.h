#pragma once
// Supervised data as it came off DDS: camera images paired with the expert's action
// of the same StepKey, in key order (env id, episode, step). Torch-free; the trainer
// turns it into tensors (learning/sl_dataset.h).

#include <array>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace vpf::trainer {

constexpr size_t kImageBytes = 64 * 64 * 3;  // vpf::msg::IMAGE_BYTES

struct StepId {
  uint32_t env_id = 0, episode = 0, step = 0;
  auto tie() const { return std::tie(env_id, episode, step); }
  bool operator<(const StepId& o) const { return tie() < o.tie(); }
  bool operator==(const StepId& o) const { return tie() == o.tie(); }
};

struct ExpertSamples {
  std::vector<uint8_t> pixels;                  // size() * kImageBytes, RGB HWC per image
  std::vector<std::array<double, 2>> action_m;  // (dx_m, dy_m)
  std::vector<StepId> keys;
  std::string action_frame;  // "camera" or "workbench" (every action's)
  std::string conventions;   // the data's envs' (pipeline/conventions.h); "": unknown
  size_t size() const { return keys.size(); }
};

}  // namespace vpf::trainer
