# The shared DDS layer: participant and QoS from one XML profile file, typed
# writer/reader helpers, topic names, command-line and error handling.
add_library(vpf_pipeline STATIC
  child_processes.cc command_main.cc cpu_features.cc dds_options.cc discovery_servers.cc participant.cc reader.cc
  batch_writer.cc conventions.cc message_names.cc sample_identity.cc stop.cc topics.cc writer.cc)
target_link_libraries(vpf_pipeline PUBLIC vpf_idl vpf_root_includes vpf_data_paths vpf_json Threads::Threads PRIVATE vpf_warnings)

# JSON files and --json output (nlohmann-json), for every library and command.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(vpf_json STATIC json.cc)
target_link_libraries(vpf_json PUBLIC vpf_root_includes nlohmann_json::nlohmann_json PRIVATE vpf_warnings)

# Command lines: CLI11 (header-only); --version prints the version and git revision.
find_package(CLI11 2.1 REQUIRED)
add_library(vpf_version STATIC version.cc)
target_link_libraries(vpf_version PUBLIC vpf_root_includes PRIVATE vpf_warnings)
target_compile_definitions(vpf_version PRIVATE VPF_VERSION="${PROJECT_VERSION}" VPF_GIT_REVISION="${VPF_GIT_REVISION}")
# Log lines with levels and timestamps (--verbose / --quiet of every command).
add_library(vpf_log STATIC log.cc)
target_link_libraries(vpf_log PUBLIC vpf_root_includes PRIVATE vpf_warnings)
# vpf_cli: also for the torch-free report tools, which need no DDS.
add_library(vpf_cli STATIC cli_args.cc)
target_link_libraries(vpf_cli PUBLIC vpf_root_includes vpf_version vpf_log PRIVATE CLI11::CLI11 vpf_warnings)
target_link_libraries(vpf_pipeline PUBLIC vpf_cli)
