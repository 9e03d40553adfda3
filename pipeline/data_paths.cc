#include "pipeline/data_paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace vpf {

std::string data_dir() {
  if (const char* dir = std::getenv("VPF_DATA_DIR"); dir != nullptr && *dir != '\0') return dir;
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  // Without /proc (not Linux) fall back to the working directory's share/vpf.
  const std::filesystem::path bin = error ? std::filesystem::path("bin") : self.parent_path();
  return (bin.parent_path() / "share" / "vpf").lexically_normal().string();
}

std::string data_file(const std::string& relative) { return data_dir() + "/" + relative; }

}  // namespace vpf
