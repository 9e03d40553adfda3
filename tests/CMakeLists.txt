find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file: tests/unit/<lib>_<what>_test.cc -> vpf_<lib>_<what>_test,
# linked against vpf_<lib> (robot, path, camera, pipeline, sim, monitor ...).
# Adding a test is adding a file.
file(GLOB VPF_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cc)
foreach(test_source ${VPF_UNIT_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  string(REGEX MATCH "^[a-z]+" test_lib ${test_name})
  if(NOT TARGET vpf_${test_lib})
    continue()   # its library is not part of this build (VPF_SIM_LIBS_ONLY)
  endif()
  add_executable(vpf_${test_name} ${test_source})
  target_link_libraries(vpf_${test_name} PRIVATE vpf_${test_lib} vpf_root_includes vpf_warnings GTest::gtest_main)
  if(test_name STREQUAL "gateway_scores_like_the_sim_test" OR test_lib STREQUAL "trainer")
    # the two sides it compares; the trainer's tests render their images with the sim
    target_link_libraries(vpf_${test_name} PRIVATE vpf_sim)
  endif()
  if(test_lib STREQUAL "foxglove")   # checks the frames' rotations with Eigen
    target_link_libraries(vpf_${test_name} PRIVATE Eigen3::Eigen)
  endif()
  target_compile_definitions(vpf_${test_name} PRIVATE VPF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # What depends on the CPU's kind (training precision, libtorch's kernels) is labelled, so
  # .ci/run can run it again as on an AVX2-only CPU without bf16 (scripts/as_cpu.sh). One
  # label each: gtest_discover_tests cannot pass a list.
  set(label unit)
  if(test_lib MATCHES "^(trainer|demo)$" OR test_name STREQUAL "pipeline_cpu_features_test")
    set(label cpu_dependent)
  endif()
  gtest_discover_tests(vpf_${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endforeach()

if(NOT VPF_SIM_LIBS_ONLY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()

# The installed CMake package: a separate project finds it (find_package(vpf CONFIG)), builds
# a node on vpf::pipeline and vpf::msgs, and that node receives a `vpf sim` episode.
if(NOT VPF_SIM_LIBS_ONLY)
  add_test(NAME Package.AnOutsideProjectBuildsANodeThatReceivesTheSim
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run_consumer_test.sh ${CMAKE_BINARY_DIR} 222)
  set_tests_properties(Package.AnOutsideProjectBuildsANodeThatReceivesTheSim PROPERTIES LABELS integration TIMEOUT 300)
endif()

# Every option the README's command lines show exists in that command's --help.
if(NOT VPF_SIM_LIBS_ONLY AND VPF_WITH_TORCH)   # the README runs vpf train and vpf eval
  add_test(NAME Docs.EveryReadmeOptionIsInHelp
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_options/check_readme_options.sh
                   $<TARGET_FILE:vpf> ${CMAKE_SOURCE_DIR}/README.md)
  add_test(NAME Docs.ReadmeOptionCheckCatchesAMadeUpOption
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_options/check_readme_options.sh
                   --self-test $<TARGET_FILE:vpf>)
  set_tests_properties(Docs.EveryReadmeOptionIsInHelp Docs.ReadmeOptionCheckCatchesAMadeUpOption
                       PROPERTIES LABELS unit TIMEOUT 120)
endif()

# bash completion: commands, subcommands and options as each command's --help lists them.
if(NOT VPF_SIM_LIBS_ONLY AND VPF_WITH_TORCH)   # it completes vpf train and vpf eval too
  add_test(NAME Completion.BashCompletesCommandsSubcommandsAndOptions
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion/check_completion.sh $<TARGET_FILE:vpf>
                   ${CMAKE_SOURCE_DIR}/cli/completion/vpf.bash)
  set_tests_properties(Completion.BashCompletesCommandsSubcommandsAndOptions PROPERTIES LABELS unit TIMEOUT 120)
endif()

# The man pages (cmake/man_pages.cmake), where help2man is installed.
find_program(VPF_HELP2MAN help2man)
find_program(VPF_MAN man)
if(NOT VPF_SIM_LIBS_ONLY AND VPF_HELP2MAN AND VPF_MAN)
  add_test(NAME Docs.EveryProgramHasAManPageWithItsOptions
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion/check_man_pages.sh ${CMAKE_BINARY_DIR}/share/man/man1
                   vpf vpf-sim vpf-record vpf-replay vpf-bag vpf-bridge vpf-monitor vpf-gateway)
  set_tests_properties(Docs.EveryProgramHasAManPageWithItsOptions PROPERTIES LABELS unit TIMEOUT 60)
endif()

# Portable binaries: vpf's programs stay on the x86-64 baseline (no -march), so one build runs
# on AVX2-only and AVX-512 machines alike; libtorch dispatches its own kernels at run time.
if(NOT VPF_SIM_LIBS_ONLY)
  set(vpf_programs vpf vpf-sim vpf-farm vpf-monitor vpf-record vpf-replay vpf-bag vpf-bridge vpf-gateway
                   vpf-rsi-emulator vpf-export vpf-train vpf-eval vpf-demo)
  list(TRANSFORM vpf_programs PREPEND ${CMAKE_BINARY_DIR}/bin/)
  add_test(NAME Portable.EveryProgramUsesTheX86_64BaselineOnly
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/portable/check_baseline_isa.sh ${vpf_programs})
  add_test(NAME Portable.TheCheckCatchesAnAvx2Program
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/portable/check_catches_avx2.sh ${CMAKE_CXX_COMPILER})
  set_tests_properties(Portable.EveryProgramUsesTheX86_64BaselineOnly Portable.TheCheckCatchesAnAvx2Program
                       PROPERTIES LABELS unit TIMEOUT 300)
endif()

# The tree is formatted by its .clang-format (scripts/format.sh formats it).
find_program(VPF_CLANG_FORMAT clang-format)
if(VPF_CLANG_FORMAT)
  add_test(NAME Style.EveryCxxFileIsClangFormatted COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/format.sh --check)
  set_tests_properties(Style.EveryCxxFileIsClangFormatted PROPERTIES LABELS unit TIMEOUT 300)
endif()
