# Man pages generated from each program's --help by help2man (`man vpf-record`), installed with
# the program's component; and the bash completion (cli/completion/vpf.bash). Without help2man
# the pages are skipped, with a note: nothing else depends on them.
find_program(HELP2MAN help2man)
install(FILES cli/completion/vpf.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME vpf COMPONENT gateway)
if(NOT HELP2MAN)
  message(STATUS "help2man not found: no man pages (apt-get install help2man)")
  return()
endif()

# What each page's NAME line says.
set(vpf_man_vpf "visual path following for industrial robots over DDS: runs vpf-COMMAND")
set(vpf_man_vpf-sim "Bullet simulation of the line-following robot cell, publishing on DDS")
set(vpf_man_vpf-farm "several vpf sim environments with consecutive env ids")
set(vpf_man_vpf-monitor "live view of every vpf topic")
set(vpf_man_vpf-record "record vpf topics (and Foxglove's view of them) to MCAP files")
set(vpf_man_vpf-replay "play an MCAP recording back onto DDS")
set(vpf_man_vpf-bag "inspect or recover vpf MCAP recordings")
set(vpf_man_vpf-bridge "serve the live vpf topics to Foxglove over WebSocket")
set(vpf_man_vpf-train "supervised, PPO and hybrid training from DDS streams")
set(vpf_man_vpf-eval "closed-loop evaluation of a policy, and the paper's Table IV")
set(vpf_man_vpf-demo "the hybrid-learning method end to end")
set(vpf_man_vpf-gateway "KUKA RSI to DDS gateway for the robot PC")
set(vpf_man_vpf-export "export a trajectory for the real robot (KRL)")
set(vpf_man_vpf-rsi-emulator "a simulated KUKA controller speaking RSI")

set(VPF_MAN_DIR ${CMAKE_BINARY_DIR}/share/man/man1)
set(vpf_man_pages)
foreach(program ${vpf_gateway_programs} ${vpf_full_programs})
  set(page ${VPF_MAN_DIR}/${program}.1)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VPF_MAN_DIR}
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${PROJECT_VERSION}
            --name=${vpf_man_${program}} --output=${page} $<TARGET_FILE:${program}>
    DEPENDS ${program}
    COMMENT "help2man: ${program}.1"
    VERBATIM)
  list(APPEND vpf_man_pages ${page})
  if(program IN_LIST vpf_gateway_programs)
    install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT gateway)
  else()
    install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT full)
  endif()
endforeach()
add_custom_target(vpf_man_pages ALL DEPENDS ${vpf_man_pages})
