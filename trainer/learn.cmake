# The libtorch part of trainer/ (included by trainer/CMakeLists.txt): networks (nets/),
# scaling, checkpoints and training loops (learning/), DDS data collection (data/),
# as the library vpf_trainer, plus the `vpf-train` command.
# Torch headers cost ~20 s and ~1.2 GB per translation unit (measured here): only the .cc
# files that need them include them; data/ and train_main.cc stay torch-free.
find_package(Torch REQUIRED)
# Torch's imported targets are local to this folder; tests/ and bench/ link vpf_trainer
# and so need them too.
get_property(vpf_torch_targets DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY IMPORTED_TARGETS)
foreach(target ${vpf_torch_targets})
  if(target MATCHES "^(torch|torch_cpu|torch_library|c10|caffe2::.*|protobuf::.*)$")
    set_target_properties(${target} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()

file(GLOB VPF_TRAINER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/nets/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/learning/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/data/*.cc)
add_library(vpf_trainer STATIC ${VPF_TRAINER_SOURCES})
# vpf_sim_options: the sim's options (--realism is checked before envs start), never the
# world: the trainer learns from DDS streams and links no simulation code.
# vpf_report: plot_rewards (Fig. 6b) for `vpf train ppo` (torch-free PNG plots).
target_link_libraries(vpf_trainer PUBLIC ${TORCH_LIBRARIES} vpf_sim_options vpf_pipeline vpf_report vpf_root_includes
                      PRIVATE vpf_warnings)

add_executable(vpf-train ${CMAKE_CURRENT_SOURCE_DIR}/train_main.cc)
target_link_libraries(vpf-train PRIVATE vpf_trainer vpf_warnings)

# `vpf eval`: a checkpoint as a policy (trainer/policy/checkpoint_policy.cc is the one
# libtorch TU here) run closed loop against an env over DDS (its own `vpf sim --mode env`
# child, or --drive-env K); eval_main.cc itself is torch-free.
file(GLOB VPF_POLICY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/policy/*.cc)
add_library(vpf_policy STATIC ${VPF_POLICY_SOURCES})
target_link_libraries(vpf_policy PUBLIC vpf_trainer vpf_eval_results PRIVATE vpf_warnings)
add_executable(vpf-eval ${CMAKE_CURRENT_SOURCE_DIR}/eval_main.cc)
target_link_libraries(vpf-eval PRIVATE vpf_policy vpf_warnings)
add_dependencies(vpf-eval vpf-sim)   # its own env: vpf-sim from the same bin/

# `vpf demo`: the whole method as child processes (demo/); it needs the trainer, so it
# is built only where libtorch is.
if(EXISTS ${CMAKE_SOURCE_DIR}/demo/CMakeLists.txt)
  add_subdirectory(${CMAKE_SOURCE_DIR}/demo ${CMAKE_BINARY_DIR}/demo)
endif()
