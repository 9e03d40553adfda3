# vpf_rsi: the pure core of the robot gateway: KUKA RSI message parsing and formatting, the
# motion limiter (the one place where speed/accel/workspace/watchdog limits are enforced),
# and an RSI controller emulator over loopback UDP for tests. No DDS, no camera, no libtorch.
add_library(vpf_rsi STATIC
  rsi_xml.cc
  rsi_message.cc
  rsi_reply.cc
  motion_limiter.cc
  rsi_emulator.cc
  rsi_datagrams.cc
)
target_link_libraries(vpf_rsi
  PUBLIC vpf_root_includes Eigen3::Eigen
  PRIVATE vpf_warnings)
