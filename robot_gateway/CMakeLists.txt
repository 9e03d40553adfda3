# The robot side: the RSI <-> DDS gateway, its pure core (rsi/), and KRL export.
# Builds and runs without libtorch: a robot PC gets small binaries.
add_subdirectory(rsi)

add_library(vpf_krl STATIC krl/krl_export.cc)
target_link_libraries(vpf_krl PUBLIC vpf_path vpf_root_includes PRIVATE vpf_warnings)

add_executable(vpf-export export_main.cc)
target_link_libraries(vpf-export PRIVATE vpf_krl vpf_pipeline vpf_warnings)

# vpf_gateway: config, the RSI cycle thread, the camera thread and the DDS node.
add_library(vpf_gateway STATIC
  gateway/gateway_config.cc
  gateway/rsi_server.cc
  gateway/camera_source.cc
  gateway/dds_camera_source.cc
  gateway/gateway_backend.cc
  gateway/gateway_node.cc
  gateway/gateway_summary.cc)
target_link_libraries(vpf_gateway
  PUBLIC vpf_rsi vpf_pipeline vpf_task vpf_env_server yaml-cpp ${OpenCV_LIBS} Threads::Threads
  PRIVATE vpf_warnings)

add_executable(vpf-gateway gateway_main.cc)
target_link_libraries(vpf-gateway PRIVATE vpf_gateway vpf_warnings)

# `vpf rsi-emulator`: the controller emulator as a program, for dry runs on the robot PC.
add_executable(vpf-rsi-emulator rsi_emulator_main.cc)
target_link_libraries(vpf-rsi-emulator PRIVATE vpf_rsi vpf_pipeline vpf_warnings)
