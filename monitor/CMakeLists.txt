# vpf monitor: live statistics of every topic.
add_library(vpf_monitor STATIC topic_stats.cc monitor.cc monitor_render.cc)
target_link_libraries(vpf_monitor PUBLIC vpf_pipeline PRIVATE vpf_warnings)

add_executable(vpf-monitor main.cc)
target_link_libraries(vpf-monitor PRIVATE vpf_monitor vpf_warnings)
