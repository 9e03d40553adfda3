# The robot side: KRL export now; the RSI gateway (rsi/) joins as it lands.
# Builds and runs without libtorch: a robot PC gets small binaries.
add_subdirectory(rsi)

add_library(vpf_krl STATIC krl/krl_export.cc)
target_link_libraries(vpf_krl PUBLIC vpf_path vpf_root_includes PRIVATE vpf_warnings)

add_executable(vpf-export export_main.cc)
target_link_libraries(vpf-export PRIVATE vpf_krl vpf_pipeline vpf_warnings)
