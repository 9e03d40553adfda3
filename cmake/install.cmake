# `cmake --install` (GNUInstallDirs) and the Debian packages (`cpack -G DEB` in the build folder).
# Two components:
#  - gateway: what the robot PC needs, no libtorch: vpf-gateway, the `vpf` umbrella, the RSI
#    controller emulator (dry runs), the KRL export and the monitor; the DDS profiles, the example gateway.yaml, the robot side
#    (robot_gateway/kuka/), the DDS Security script and the systemd unit of docs/gateway.md.
#  - full: the simulation, recorder, trainer, evaluation and demo (needs the gateway package).
# Data go to share/vpf, where the programs look for them beside their bin/ (pipeline/data_paths.h).
set(VPF_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/vpf)

set(vpf_gateway_programs vpf vpf-gateway vpf-rsi-emulator vpf-export vpf-monitor)
set(vpf_full_programs)
foreach(program vpf-sim vpf-farm vpf-record vpf-replay vpf-bag vpf-train vpf-eval vpf-demo)
  if(TARGET ${program})   # the trainer's are absent in a VPF_WITH_TORCH=OFF build
    list(APPEND vpf_full_programs ${program})
  endif()
endforeach()
install(TARGETS ${vpf_gateway_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gateway)
install(TARGETS ${vpf_full_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT full)

install(FILES pipeline/profiles/vpf_dds_profiles.xml DESTINATION ${VPF_DATA_DESTINATION}/profiles COMPONENT gateway)
install(FILES sim_publisher/robots/irb4600.urdf sim_publisher/robots/kr6r900.urdf
        DESTINATION ${VPF_DATA_DESTINATION}/robots COMPONENT gateway)
install(FILES robot_gateway/config/gateway.yaml DESTINATION ${VPF_DATA_DESTINATION}/config COMPONENT gateway)
install(DIRECTORY robot_gateway/kuka/ DESTINATION ${VPF_DATA_DESTINATION}/kuka COMPONENT gateway)
install(PROGRAMS robot_gateway/security/make_dds_security.sh DESTINATION ${VPF_DATA_DESTINATION}/security
        COMPONENT gateway)
# lib/systemd/system under the prefix: /usr/lib/systemd/system for the Debian package.
install(FILES robot_gateway/systemd/vpf-gateway.service DESTINATION lib/systemd/system COMPONENT gateway)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vpf)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "vpf maintainers <vpf@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "camera-guided path following for industrial robots over DDS")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL gateway full)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)   # Depends: from the programs' shared libraries
set(CPACK_DEBIAN_GATEWAY_PACKAGE_NAME vpf-gateway)
set(CPACK_DEBIAN_GATEWAY_DESCRIPTION "vpf robot gateway: KUKA RSI <-> DDS, for the robot PC (no libtorch)")
set(CPACK_DEBIAN_FULL_PACKAGE_NAME vpf)
set(CPACK_DEBIAN_FULL_PACKAGE_DEPENDS "vpf-gateway (= ${PROJECT_VERSION})")
include(CPack)
