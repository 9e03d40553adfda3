# The Bullet simulation: two pure libraries (robot, camera; paths and scoring are task/'s)
# and the DDS-facing environment that ties them together (vpf_sim), plus `vpf-sim`.
add_subdirectory(robot)
add_subdirectory(camera)

file(GLOB VPF_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/env/*.cc)
add_library(vpf_sim STATIC ${VPF_SIM_SOURCES})
target_link_libraries(vpf_sim PUBLIC vpf_robot vpf_task vpf_camera vpf_pipeline vpf_env_server PRIVATE vpf_warnings)

add_executable(vpf-sim main.cc)
target_link_libraries(vpf-sim PRIVATE vpf_sim vpf_warnings)
