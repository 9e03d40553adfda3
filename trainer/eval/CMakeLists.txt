# vpf_eval: closed-loop evaluation of any policy (a function image -> step) in an
# in-process simulation (paper §7), no DDS and no libtorch; results as vpf_report data.
add_library(vpf_eval STATIC
  eval_runner.cc
  eval_figures.cc)
target_link_libraries(vpf_eval
  PUBLIC vpf_sim vpf_report
  PRIVATE vpf_warnings)
