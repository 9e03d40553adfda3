# Foxglove's view of vpf: the camera image as foxglove::RawImage and the TCP pose as
# foxglove::FrameTransform (OMG IDL schemas, CDR messages), written into recordings by
# `vpf record` and served live by `vpf bridge` (Foxglove WebSocket protocol).
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(VPF_FOXGLOVE_IDL ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_schemas.idl)
set(VPF_FOXGLOVE_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/foxglove)
set(VPF_FOXGLOVE_SOURCES ${VPF_FOXGLOVE_OUT}/foxglove_schemas.cxx)
# Only the types and their CDR (no PubSubTypes): these messages never travel over DDS.
add_custom_command(
  OUTPUT ${VPF_FOXGLOVE_SOURCES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${VPF_FOXGLOVE_OUT}
  COMMAND ${FASTDDSGEN} -cs -replace -d ${VPF_FOXGLOVE_OUT} ${VPF_FOXGLOVE_IDL} > ${VPF_FOXGLOVE_OUT}/fastddsgen.log
  DEPENDS ${VPF_FOXGLOVE_IDL}
  COMMENT "fastddsgen: generating Foxglove schema types from foxglove_schemas.idl"
  VERBATIM)
add_library(vpf_foxglove_types STATIC ${VPF_FOXGLOVE_SOURCES})
target_include_directories(vpf_foxglove_types SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vpf_foxglove_types PUBLIC fastcdr)

# The IDL text is the schema of every Foxglove channel: embedded, so binaries need no source tree.
file(READ ${VPF_FOXGLOVE_IDL} VPF_FOXGLOVE_IDL_TEXT)
configure_file(schema_text.cc.in ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VPF_FOXGLOVE_IDL})

# The views and the WebSocket protocol's messages: pure code, no sockets.
add_library(vpf_foxglove STATIC observation_views.cc ws_protocol.cc ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cc)
target_link_libraries(vpf_foxglove PUBLIC vpf_idl vpf_foxglove_types vpf_root_includes PRIVATE vpf_json vpf_warnings)

# The Foxglove WebSocket server (Boost.Beast, header-only) and `vpf bridge`.
find_package(Boost 1.74 REQUIRED)
add_library(vpf_foxglove_ws STATIC ws_server.cc)
target_link_libraries(vpf_foxglove_ws PUBLIC vpf_foxglove PRIVATE Boost::boost vpf_pipeline vpf_log Threads::Threads vpf_warnings)
add_library(vpf_bridge STATIC bridge.cc)
target_link_libraries(vpf_bridge PUBLIC vpf_foxglove_ws vpf_recorder PRIVATE vpf_warnings)
add_executable(vpf-bridge bridge_main.cc)
target_link_libraries(vpf-bridge PRIVATE vpf_bridge vpf_cli vpf_warnings)
