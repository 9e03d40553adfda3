# The MCAP file layer (mcap.dev/spec): writer, reader, recovery. Pure file format, no DDS:
# the recorder (vpf record / replay / bag) sits on top of it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)  # CRC-32

add_library(vpf_mcap STATIC
  byte_parser.cc chunk_builder.cc chunk_decoder.cc compression.cc crc32.cc file_sink.cc
  file_source.cc mcap_info.cc mcap_reader.cc mcap_reader_linear.cc mcap_reader_messages.cc
  mcap_records.cc mcap_records_parse.cc mcap_recover.cc mcap_writer.cc mcap_writer_summary.cc
  record_scanner.cc)
target_link_libraries(vpf_mcap PUBLIC vpf_root_includes PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB vpf_warnings)
