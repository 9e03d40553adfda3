#pragma once
// Saving camera frames for inspection (`--render-to DIR`).

#include <cstdint>
#include <string>

namespace vpf::sim {

// Writes an RGB image (w × h × 3 bytes, row-major, row 0 at the top) as a PNG file.
// Throws std::invalid_argument for a null buffer or non-positive size, and
// std::runtime_error naming `file` if it cannot be written (missing folder, no permission).
void write_png(const std::string& file, const uint8_t* rgb, int w, int h);

}  // namespace vpf::sim
