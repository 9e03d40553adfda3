// Counts the camera frames on vpf/observation until COUNT arrived (exit 0) or 60 s passed
// (exit 1), checking that their sequence numbers run 1, 2, ... with no gap.
//   observation_counter DOMAIN COUNT
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "idl/vpf_topics.h"
#include "pipeline/participant.h"
#include "pipeline/reader.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: observation_counter DOMAIN COUNT\n");
    return 2;
  }
  const auto domain = static_cast<uint32_t>(std::atoi(argv[1]));
  const auto expected = static_cast<uint64_t>(std::atoll(argv[2]));
  vpf::Participant participant(vpf::DdsOptions{domain, "vpf_local", VPF_PROFILES_FILE, "observation counter", {}});
  std::atomic<uint64_t> received{0}, out_of_order{0};
  vpf::CallbackReader<vpf::msg::Observation> reader(
      participant, [&](vpf::msg::Observation& observation, const vpf::SampleIdentity& id) {
        if (id.sequence_number != received.load() + 1) out_of_order.fetch_add(1);
        received.fetch_add(1);
      });
  std::printf("ready\n");
  std::fflush(stdout);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (received.load() < expected && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::printf("received %llu of %llu observations, %llu out of order\n",
              static_cast<unsigned long long>(received.load()), static_cast<unsigned long long>(expected),
              static_cast<unsigned long long>(out_of_order.load()));
  return received.load() == expected && out_of_order.load() == 0 ? 0 : 1;
}
