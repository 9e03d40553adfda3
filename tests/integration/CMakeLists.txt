# Integration tests: real vpf processes talking over real DDS. Each test file
# uses its own DDS domain ids (noted at its top) so that ctest -j never mixes them.
add_library(vpf_test_process STATIC child_process.cc emulated_hosts.cc)
target_link_libraries(vpf_test_process PUBLIC vpf_root_includes)
target_compile_definitions(vpf_test_process PUBLIC VPF_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

# The trainer's side of one scripted env exchange, as a process to run on an emulated host.
add_executable(vpf_test_env_driver tools/env_step_driver.cc)
target_link_libraries(vpf_test_env_driver PRIVATE vpf_pipeline vpf_warnings)

file(GLOB VPF_INTEGRATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${VPF_INTEGRATION_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  if(test_name MATCHES "^(train|eval|demo)_" AND NOT TARGET vpf-train)
    continue()   # a build without libtorch (VPF_WITH_TORCH=OFF) has no trainer to test
  endif()
  add_executable(vpf_it_${test_name} ${test_source})
  target_link_libraries(vpf_it_${test_name} PRIVATE vpf_sim vpf_recorder vpf_rsi vpf_test_process vpf_warnings GTest::gtest_main)
  if(test_name STREQUAL "train_env_driver_test")   # the trainer's DDS driver itself
    target_link_libraries(vpf_it_${test_name} PRIVATE vpf_trainer)
  endif()
  target_compile_definitions(vpf_it_${test_name} PRIVATE VPF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             VPF_BUILD_DIR="${CMAKE_BINARY_DIR}" VPF_CMAKE_COMMAND="${CMAKE_COMMAND}"
                             VPF_TEST_ENV_DRIVER="$<TARGET_FILE:vpf_test_env_driver>")
  # The processes under test must be built first.
  add_dependencies(vpf_it_${test_name} vpf vpf-sim vpf-farm vpf-monitor vpf-record vpf-replay vpf-bag vpf-bridge vpf_test_env_driver)
  if(VPF_BUILD_BENCH)   # defined later (bench/ comes after tests/); some tests run it
    add_dependencies(vpf_it_${test_name} vpf_bench_observation_delivery)
  endif()
  foreach(optional_tool vpf-gateway vpf-rsi-emulator vpf-export vpf-train vpf-eval vpf-demo)   # absent from a VPF_WITH_TORCH=OFF build
    if(TARGET ${optional_tool})
      add_dependencies(vpf_it_${test_name} ${optional_tool})
    endif()
  endforeach()
  set(serial FALSE)
  # Hard real-time measurements run alone, and so do the gateway's motion cases: they check
  # where 4 ms RSI cycles took the TCP, and beside a training test on a 2-core machine (ctest
  # -j2 in CI) replies came late enough to miss millimetres and degrees.
  if(test_name MATCHES "timing|^gateway_(motion|parity)_test$")
    set(serial TRUE)
  endif()
  # ctest runs every test case as its own process; cases of one file share its DDS domains
  # (and a suite set-up, e.g. eval_cli's training run), so they must never overlap.
  # Files that run the RSI emulator (a SCHED_FIFO cycle) beside a gateway share one lock
  # instead of their own: two such real-time pairs on a 2-core machine make each other's
  # replies late. (It still keeps a file's cases apart.)
  # The emulated-hosts files join that lock too: each runs many processes at once (a farm,
  # a trainer, sims on three hosts), and beside them the real-time pair missed cycles.
  set(label integration)
  if(test_name MATCHES "^(train|eval|demo)_")   # they train or run policies: CPU-dependent (tests/CMakeLists.txt)
    set(label cpu_dependent)
  endif()
  set(lock vpf_it_${test_name})
  if(test_name MATCHES "^(gateway_motion|gateway_parity|dds_security|install|eval_cli|eval_robot_loop|hosts_.*)_test$")
    set(lock vpf_rsi_cell)
  endif()
  # ctest's own timeout (scripts/test.sh: 300 s) unless a file's cases need more on a slow or
  # loaded machine: a whole (smoke-sized) demo each (kDemoLimit), or a short PPO training, which
  # is what those files test (up to 243 s measured with both cores kept busy by stress-ng).
  set(longer_timeout)
  if(test_name STREQUAL "demo_smoke_test")
    set(longer_timeout TIMEOUT 1200)
  elseif(test_name MATCHES "^(train_ppo_dds|hosts_sim_farm|hosts_network_faults)_test$")
    set(longer_timeout TIMEOUT 900)
  endif()
  # A file that defines TEST(SuiteCheckpoint, IsTrained) trains the checkpoint its cases share
  # in a step of its own, before them, with a timeout long enough for a slow CPU (fp32 where
  # bf16 is not native): a slow machine makes that step slow, not a case red
  # (suite_checkpoint.h). Its cases require it; their own timeouts never include training.
  file(STRINGS ${test_source} suite_checkpoint_case REGEX "^TEST\\(SuiteCheckpoint, IsTrained\\)")
  if(suite_checkpoint_case)
    add_test(NAME ${test_name}.TrainsItsSuiteCheckpoint
             COMMAND vpf_it_${test_name} --gtest_filter=SuiteCheckpoint.IsTrained)
    set_tests_properties(${test_name}.TrainsItsSuiteCheckpoint PROPERTIES
                         LABELS "${label};suite_checkpoint" TIMEOUT 3000 RESOURCE_LOCK ${lock}
                         FIXTURES_SETUP ${test_name}_checkpoint)
    gtest_discover_tests(vpf_it_${test_name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-SuiteCheckpoint.*"
                         PROPERTIES LABELS ${label} RUN_SERIAL ${serial} RESOURCE_LOCK ${lock} ${longer_timeout}
                                    FIXTURES_REQUIRED ${test_name}_checkpoint)
  else()
    gtest_discover_tests(vpf_it_${test_name} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${label} RUN_SERIAL ${serial} RESOURCE_LOCK ${lock} ${longer_timeout})
  endif()
endforeach()

# Zero loss is not negotiable for training data: 20 000 observations between two
# processes, every sequence number counted and every payload byte checked, under the
# QoS vpf/observation uses (stream), with and without reader batching.
if(VPF_BUILD_BENCH)
add_test(NAME ObservationDelivery.StreamLosesNothing
         COMMAND vpf_bench_observation_delivery --role pair --profile stream --count 20000 --domain 117)
add_test(NAME ObservationDelivery.BatchedStreamLosesNothing
         COMMAND vpf_bench_observation_delivery --role pair --profile stream --batch-us 200 --count 20000 --domain 118)
# The same checks for each other path a sample can take: delivered in the receive thread
# (CallbackReader), to two reader processes, and 8 to a sample on vpf/observation_batch
# to either kind of reader.
add_test(NAME ObservationDelivery.CallbackReaderLosesNothing
         COMMAND vpf_bench_observation_delivery --role pair --reader callback --count 20000 --domain 214)
add_test(NAME ObservationDelivery.TwoReaderProcessesLoseNothing
         COMMAND vpf_bench_observation_delivery --role pair --reader callback --readers 2 --count 20000 --domain 215)
add_test(NAME ObservationDelivery.BatchTopicLosesNothingToAPullReader
         COMMAND vpf_bench_observation_delivery --role pair --writer batch --count 40003 --domain 216)
add_test(NAME ObservationDelivery.BatchTopicLosesNothingToACallbackReader
         COMMAND vpf_bench_observation_delivery --role pair --writer batch --reader callback --count 40003 --domain 217)
# A reader that takes nothing for 1 s: its ring and DDS history fill, the writer waits, and
# taking again must drain everything in order.
add_test(NAME ObservationDelivery.APausedPullReaderLosesNothing
         COMMAND vpf_bench_observation_delivery --role pair --pause-ms 1000 --count 5000 --domain 218)
set_tests_properties(ObservationDelivery.StreamLosesNothing ObservationDelivery.BatchedStreamLosesNothing
                     ObservationDelivery.APausedPullReaderLosesNothing ObservationDelivery.CallbackReaderLosesNothing ObservationDelivery.TwoReaderProcessesLoseNothing
                     ObservationDelivery.BatchTopicLosesNothingToAPullReader
                     ObservationDelivery.BatchTopicLosesNothingToACallbackReader
                     PROPERTIES LABELS integration TIMEOUT 180)
endif()
