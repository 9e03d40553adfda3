# vpf_rsi: the pure core of the robot gateway: KUKA RSI message parsing and formatting, the
# motion limiter (the one place where speed/accel/workspace/watchdog limits are enforced),
# the arm behind RSI (delay, servo lag) and the KR 6 cell table that gateway and sim share,
# and an RSI controller emulator over loopback UDP for tests. No DDS, no camera, no libtorch.
add_library(vpf_rsi STATIC
  rsi_xml.cc
  rsi_message.cc
  rsi_reply.cc
  motion_limiter.cc
  arm_model.cc
  kr6_cell.cc
  rsi_emulator.cc
  rsi_datagrams.cc
)
target_link_libraries(vpf_rsi
  PUBLIC vpf_root_includes Eigen3::Eigen
  PRIVATE vpf_warnings)
