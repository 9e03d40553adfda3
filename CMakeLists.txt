cmake_minimum_required(VERSION 3.25)
project(vpf VERSION 0.1.0 LANGUAGES CXX)
# compile_commands.json in the build folder, for clangd, clang-tidy and editors.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# vpf: camera-guided path following for industrial robots, every byte over DDS.
# Layout (docs/reference.md): idl/ -> generated topic types; pipeline/ -> DDS layer;
# sim_publisher/ -> Bullet world; monitor/ -> live view; cli/ -> the `vpf` umbrella.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Every executable lands in one folder so `vpf` finds its sub-commands beside itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VPF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VPF_BUILD_BENCH "Build the benchmarks in bench/" ON)
# OFF: a robot-PC build (gateway, sim, recorder, eval statistics) that needs no libtorch.
option(VPF_WITH_TORCH "Build the libtorch trainer (networks, SL, PPO)" ON)

# Project-wide warnings, only on our own targets (generated code is compiled without them).
add_library(vpf_warnings INTERFACE)
target_compile_options(vpf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# Includes are rooted at the repository: #include "pipeline/participant.h".
add_library(vpf_root_includes INTERFACE)
# Installed (the vpf CMake package), the same headers sit under include/vpf.
target_include_directories(vpf_root_includes INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                                       $<INSTALL_INTERFACE:include/vpf>)

# Stamped into recordings' metadata.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE VPF_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT VPF_GIT_REVISION)
  set(VPF_GIT_REVISION "unknown")
endif()

find_package(Threads REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)        # gateway.yaml
find_package(Bullet REQUIRED)          # CMake's own module; Bullet's CONFIG is broken on Debian
find_package(urdfdom REQUIRED)

# SuiteSparse 5.12 on Debian ships neither a CMake config nor a .pc file.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(vpf_cholmod INTERFACE)
target_include_directories(vpf_cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(vpf_cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

# Data files (DDS profiles, robot models, example configs) are found in share/vpf beside bin/
# (pipeline/data_paths.h), in the build tree as in an installed one: copied here, installed
# by cmake/install.cmake.
include(GNUInstallDirs)
add_library(vpf_data_paths STATIC pipeline/data_paths.cc)
target_link_libraries(vpf_data_paths PUBLIC vpf_root_includes PRIVATE vpf_warnings)
set(VPF_BUILD_DATA_DIR ${CMAKE_BINARY_DIR}/share/vpf)
function(vpf_data_files destination)   # copies into the build tree's share/vpf/<destination>
  foreach(file ${ARGN})
    get_filename_component(name ${file} NAME)
    configure_file(${CMAKE_SOURCE_DIR}/${file} ${VPF_BUILD_DATA_DIR}/${destination}/${name} COPYONLY)
  endforeach()
endfunction()
vpf_data_files(profiles pipeline/profiles/vpf_dds_profiles.xml)
vpf_data_files(robots sim_publisher/robots/irb4600.urdf sim_publisher/robots/kr6r900.urdf)

add_library(vpf_bullet INTERFACE)
target_include_directories(vpf_bullet INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(vpf_bullet INTERFACE ${BULLET_LIBRARIES})

# VPF_SIM_LIBS_ONLY builds just the three DDS-free simulation libraries and their
# tests: a quick loop for working on robot / path / camera maths.
option(VPF_SIM_LIBS_ONLY "Build only sim_publisher/{robot,camera}, task/path and their tests" OFF)
if(VPF_SIM_LIBS_ONLY)
  add_subdirectory(sim_publisher/robot)
  add_subdirectory(task)
  add_subdirectory(sim_publisher/camera)
  set(VPF_BUILD_BENCH OFF)
else()
  add_subdirectory(idl)
  add_subdirectory(pipeline)
  add_subdirectory(task)
  add_subdirectory(env_server)
  add_subdirectory(sim_publisher)
  add_subdirectory(monitor)
  add_subdirectory(foxglove)
  add_subdirectory(recorder)
  add_subdirectory(robot_gateway)
  add_subdirectory(trainer)
  add_subdirectory(cli)
endif()

if(NOT VPF_SIM_LIBS_ONLY)
  include(cmake/install.cmake)
  include(cmake/man_pages.cmake)
endif()

if(VPF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VPF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
