#pragma once
// Minimal Netpbm writers: binary PPM for colour, 8- and 16-bit PGM for depth and masks.
// Any image viewer (or ImageMagick's convert) reads them; no image library needed.

#include <cstdint>
#include <string>
#include <vector>

namespace helmsman::camtool {

// Each returns false (and leaves errno-style detail to the caller) if the file could not
// be written completely.
bool write_ppm(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb);
bool write_pgm8(const std::string& path, int width, int height,
                const std::vector<std::uint8_t>& grey);
// 16-bit PGM, big-endian samples as the format requires; maxval 65535.
bool write_pgm16(const std::string& path, int width, int height,
                 const std::vector<std::uint16_t>& values);

}  // namespace helmsman::camtool
