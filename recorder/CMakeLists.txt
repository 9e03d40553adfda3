# The recorder: MCAP files of raw DDS samples (mcap/ is the file format alone),
# and the `vpf record`, `vpf replay`, `vpf bag` commands.
add_subdirectory(mcap)

# The IDL text is every channel's MCAP schema; embed it so binaries need no source tree.
file(READ ${CMAKE_SOURCE_DIR}/idl/vpf_topics.idl VPF_IDL_TEXT)
configure_file(idl_schema.cc.in ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/idl/vpf_topics.idl)

add_library(vpf_recorder STATIC
  control.cc observation_batch_cdr.cc player_clock.cc raw_topic_reader.cc raw_type.cc record_session.cc replay_session.cc topic_catalog.cc
  recorder_cli.cc ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cc)
target_link_libraries(vpf_recorder PUBLIC vpf_pipeline vpf_mcap PRIVATE vpf_foxglove vpf_warnings)

foreach(command record replay bag)
  add_executable(vpf-${command} ${command}_main.cc)
  target_link_libraries(vpf-${command} PRIVATE vpf_recorder vpf_warnings)
endforeach()
