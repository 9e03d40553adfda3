# vpf_eval_results: what an evaluation run is and what it gives (run_trace.h: the policy's
# signature, options, traces, the eval file; the paper's figures), wherever it runs; no
# DDS, no libtorch, no simulation.
add_library(vpf_eval_results STATIC run_trace.cc eval_figures.cc)
target_link_libraries(vpf_eval_results PUBLIC vpf_sim_options vpf_report vpf_task PRIVATE vpf_warnings)

# vpf_eval: the same loop in an in-process SimWorld: the baseline of bench/eval_runs and
# what the eval statistics' unit tests run (`vpf eval` itself drives a sim over DDS).
add_library(vpf_eval STATIC eval_runner.cc)
target_link_libraries(vpf_eval PUBLIC vpf_eval_results vpf_sim PRIVATE vpf_warnings)
