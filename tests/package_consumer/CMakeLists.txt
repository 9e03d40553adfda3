# A project outside vpf that builds a DDS node against the installed vpf package: what a
# user's own node looks like (docs/library.md). Built and run by run_consumer_test.sh.
cmake_minimum_required(VERSION 3.20)
project(vpf_observation_counter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vpf 0.1 CONFIG REQUIRED)

add_executable(observation_counter observation_counter.cc)
target_link_libraries(observation_counter PRIVATE vpf::pipeline vpf::msgs)
# The installed QoS profiles (keeps DDS on this host: shared memory and loopback).
target_compile_definitions(observation_counter PRIVATE
                           VPF_PROFILES_FILE="${VPF_DATA_DIR}/profiles/vpf_dds_profiles.xml")
