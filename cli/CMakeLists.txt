# The `vpf` umbrella command: dispatches `vpf NAME` to `vpf-NAME` in the same folder.
add_executable(vpf vpf_main.cc)
target_link_libraries(vpf PRIVATE vpf_version vpf_warnings)
