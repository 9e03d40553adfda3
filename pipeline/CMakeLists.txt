# The shared DDS layer: participant and QoS from one XML profile file, typed
# writer/reader helpers, topic names, command-line and error handling.
add_library(vpf_pipeline STATIC
  child_processes.cc cli_args.cc command_main.cc dds_options.cc discovery_servers.cc participant.cc reader.cc
  batch_writer.cc conventions.cc message_names.cc sample_identity.cc stop.cc topics.cc writer.cc)
target_link_libraries(vpf_pipeline PUBLIC vpf_idl vpf_root_includes vpf_data_paths Threads::Threads PRIVATE vpf_warnings)
