# Benchmarks: each prints its figure beside a baseline measured in the same run.
# Run them all: scripts/bench.sh
add_executable(vpf_bench_observation_delivery observation_delivery.cc)
target_link_libraries(vpf_bench_observation_delivery PRIVATE vpf_pipeline vpf_warnings)

add_executable(vpf_bench_sim_steps sim_steps.cc)
target_link_libraries(vpf_bench_sim_steps PRIVATE vpf_sim vpf_warnings)

add_executable(vpf_bench_recorder_throughput recorder_throughput.cc)
target_link_libraries(vpf_bench_recorder_throughput PRIVATE vpf_sim vpf_recorder vpf_warnings)
add_dependencies(vpf_bench_recorder_throughput vpf-record vpf-replay)

if(TARGET vpf_trainer)
  add_executable(vpf_bench_trainer_sl_throughput trainer_sl_throughput.cc ${CMAKE_SOURCE_DIR}/tests/integration/child_process.cc)
  target_link_libraries(vpf_bench_trainer_sl_throughput PRIVATE vpf_trainer vpf_warnings)
  target_compile_definitions(vpf_bench_trainer_sl_throughput PRIVATE VPF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             VPF_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(vpf_bench_trainer_sl_throughput vpf-sim)
endif()

add_executable(vpf_bench_gateway_latency gateway_latency.cc ${CMAKE_SOURCE_DIR}/tests/integration/child_process.cc)
target_link_libraries(vpf_bench_gateway_latency PRIVATE vpf_rsi vpf_pipeline vpf_warnings)
target_compile_definitions(vpf_bench_gateway_latency PRIVATE VPF_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(vpf_bench_gateway_latency vpf-gateway vpf_bench_observation_delivery)

if(TARGET vpf_trainer)   # PPO env steps/s with inference, 1 and 2 `vpf sim --mode env` children
  add_executable(vpf_bench_trainer_ppo_steps trainer_ppo_steps.cc)
  target_link_libraries(vpf_bench_trainer_ppo_steps PRIVATE vpf_trainer vpf_warnings)
  add_dependencies(vpf_bench_trainer_ppo_steps vpf-sim)
endif()

if(TARGET vpf_policy)   # vpf eval over DDS vs the in-process loop it replaced, runs per minute
  add_executable(vpf_bench_eval_runs eval_runs.cc)
  target_link_libraries(vpf_bench_eval_runs PRIVATE vpf_policy vpf_eval vpf_warnings)
  target_compile_definitions(vpf_bench_eval_runs PRIVATE VPF_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(vpf_bench_eval_runs vpf-eval vpf-sim)
endif()

# Google Benchmark micro-benchmarks: sim step and render, MCAP writer (vs memcpy), CRC-32 (vs zlib).
find_package(benchmark REQUIRED)
find_package(ZLIB REQUIRED)
add_executable(vpf_bench_micro micro_benchmarks.cc)
target_link_libraries(vpf_bench_micro PRIVATE vpf_sim vpf_mcap benchmark::benchmark ZLIB::ZLIB vpf_warnings)
