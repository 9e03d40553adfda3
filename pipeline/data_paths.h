#pragma once
// Where vpf's data files are: the DDS profiles, the robot models, the example configs. They
// live in share/vpf beside the executables' bin/ — <prefix>/bin/vpf-gateway reads
// <prefix>/share/vpf/profiles/vpf_dds_profiles.xml — in an installed tree (cmake --install,
// the Debian packages) and in the build tree alike (CMake copies them to build/share/vpf), so
// no source-tree path is compiled in and an installed copy works wherever it is put.
// VPF_DATA_DIR overrides the folder. No DDS here: the simulation libraries use it too.

#include <string>

namespace vpf {

// VPF_DATA_DIR if set, else <folder of this executable>/../share/vpf.
std::string data_dir();

// data_dir() + "/" + relative, e.g. data_file("robots/kr6r900.urdf").
std::string data_file(const std::string& relative);

}  // namespace vpf
