# The Bullet simulation: two pure libraries (robot, camera; paths and scoring are task/'s)
# and the DDS-facing environment that ties them together (vpf_sim), plus `vpf-sim`.
add_subdirectory(robot)
add_subdirectory(camera)

# vpf_sim_options: how a simulation is configured (SimConfig, `vpf sim`'s flags, the
# realism cells, whose KR 6 values are vpf_rsi's kr6_cell.h) and nothing that simulates, so
# the trainer can check and forward sim options (vpf eval starts its own `vpf sim --mode
# env`) without linking the world.
set(VPF_SIM_OPTION_SOURCES env/sim_config.cc env/sim_cli.cc env/realism.cc env/realism_table.cc)
add_library(vpf_sim_options STATIC ${VPF_SIM_OPTION_SOURCES})
# (OpenCV: headers only, for the workbench style types in SimConfig.)
target_include_directories(vpf_sim_options PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(vpf_sim_options PUBLIC vpf_task vpf_pipeline vpf_rsi Eigen3::Eigen PRIVATE vpf_warnings)

file(GLOB VPF_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/env/*.cc)
foreach(option_source ${VPF_SIM_OPTION_SOURCES})
  list(REMOVE_ITEM VPF_SIM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${option_source})
endforeach()
add_library(vpf_sim STATIC ${VPF_SIM_SOURCES})
target_link_libraries(vpf_sim PUBLIC vpf_sim_options vpf_robot vpf_task vpf_camera vpf_pipeline vpf_env_server
                      PRIVATE vpf_warnings)

add_executable(vpf-sim main.cc)
target_link_libraries(vpf-sim PRIVATE vpf_sim vpf_warnings)

add_executable(vpf-farm farm_main.cc)
target_link_libraries(vpf-farm PRIVATE vpf_sim_options vpf_warnings)
