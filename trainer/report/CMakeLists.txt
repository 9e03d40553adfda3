# vpf_report: what judges a policy, without libtorch: summary statistics, significance
# tests (Mann-Whitney U, Welch's t), the eval JSON file, the Table IV comparison and
# PNG plots of the paper's figures (OpenCV drawing only).
add_library(vpf_report STATIC
  summary_stats.cc
  special_functions.cc
  mann_whitney.cc
  welch_t_test.cc
  eval_result.cc
  eval_json.cc
  table_iv.cc
  compare_command.cc
  variants_table.cc
  plot_ticks.cc
  plot.cc
  figures.cc
  csv_plot.cc
  ppo_diagnostics_plot.cc
  seed_comparison.cc
  report_cli.cc)
target_link_libraries(vpf_report
  PUBLIC vpf_root_includes vpf_json vpf_cli ${OpenCV_LIBS}
  PRIVATE vpf_warnings)
