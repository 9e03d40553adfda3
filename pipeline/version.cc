#include "pipeline/version.h"

namespace vpf {

std::string vpf_version() { return VPF_VERSION; }
std::string vpf_git_revision() { return VPF_GIT_REVISION; }
std::string vpf_version_text() { return "vpf " + vpf_version() + " (git " + vpf_git_revision() + ")"; }

}  // namespace vpf
