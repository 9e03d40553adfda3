# The task, apart from any robot: paths (path/), the camera's frame on the workbench, and
# (vpf_task) how a path is loaded and an episode scored (Eq. 9/10, progress, its end), used
# alike by the simulation, the gateway and evaluation, so they can never score differently.
add_subdirectory(path)

add_library(vpf_camera_frame STATIC camera_frame.cc)
target_link_libraries(vpf_camera_frame PUBLIC vpf_root_includes Eigen3::Eigen PRIVATE vpf_warnings)

if(NOT VPF_SIM_LIBS_ONLY)
  add_library(vpf_task STATIC episode_tracker.cc path_spec.cc)
  target_link_libraries(vpf_task PUBLIC vpf_path vpf_camera_frame vpf_idl PRIVATE vpf_warnings)
endif()
