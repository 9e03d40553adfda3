#pragma once
// What `--version` prints for every command: "vpf 0.1.0 (git 1a2b3c4)", the project version
// and the git revision the build was configured from.

#include <string>

namespace vpf {

std::string vpf_version_text();
std::string vpf_version();       // "0.1.0"
std::string vpf_git_revision();  // "1a2b3c4", "unknown" outside a git checkout

}  // namespace vpf
