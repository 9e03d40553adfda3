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

add_library(vpf_foxglove STATIC observation_views.cc ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cc)
target_link_libraries(vpf_foxglove PUBLIC vpf_idl vpf_root_includes PRIVATE vpf_foxglove_types vpf_warnings)
