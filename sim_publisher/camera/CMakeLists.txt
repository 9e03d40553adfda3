# vpf_camera: the workbench texture (drawn, photographed or randomised) and the simulated
# 64×64 RGB camera at the TCP. Pure maths and OpenCV: no DDS, no Bullet.
add_library(vpf_camera STATIC
  camera_config.cc
  line_raster.cc
  png_writer.cc
  tcp_camera.cc
  workbench.cc
  workbench_randomisation.cc)
target_link_libraries(vpf_camera
  PUBLIC vpf_root_includes Eigen3::Eigen ${OpenCV_LIBS} vpf_path vpf_camera_frame
  PRIVATE vpf_warnings)
