# vpf demo: the main job, as a conductor of child processes (no libtorch, no DDS of its
# own: every component it starts is a separate vpf executable from the same bin folder).
add_library(vpf_demo STATIC
  demo_profile.cc
  demo_report.cc
  demo_run.cc
  demo_stages.cc)
target_link_libraries(vpf_demo PUBLIC vpf_pipeline vpf_report vpf_root_includes PRIVATE vpf_warnings)

add_executable(vpf-demo demo_main.cc)
# vpf_sim_options only for the --realism parser (checked before any child starts).
target_link_libraries(vpf-demo PRIVATE vpf_demo vpf_sim_options vpf_warnings)
# The demo runs these; building vpf-demo builds them too.
add_dependencies(vpf-demo vpf vpf-sim vpf-record vpf-train vpf-eval)
