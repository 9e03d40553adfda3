# vpf_path: paths on the workbench (built-in, CSV files, resampling and CHOLMOD smoothing),
# distance to a path and the step reward. Pure maths: no DDS, no Bullet.
add_library(vpf_path STATIC
  builtin_paths.cc
  curve_builder.cc
  extra_paths.cc
  generated_paths.cc
  path_geometry.cc
  path_io.cc
  path_pieces.cc
  path_smoothing.cc
  path_validation.cc
  reward.cc
)
target_link_libraries(vpf_path
  PUBLIC vpf_root_includes Eigen3::Eigen
  PRIVATE vpf_cholmod vpf_warnings)
