#include "netpbm.hpp"

#include <fstream>

namespace helmsman::camtool {
namespace {

bool write_file(const std::string& path, const std::string& header, const char* data,
                std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << header;
  out.write(data, static_cast<std::streamsize>(size));
  return static_cast<bool>(out.flush());
}

std::string header(const char* magic, int width, int height, int maxval) {
  return std::string(magic) + "\n" + std::to_string(width) + " " + std::to_string(height) + "\n" +
         std::to_string(maxval) + "\n";
}

}  // namespace

bool write_ppm(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb) {
  return write_file(path, header("P6", width, height, 255),
                    reinterpret_cast<const char*>(rgb.data()), rgb.size());
}

bool write_pgm8(const std::string& path, int width, int height,
                const std::vector<std::uint8_t>& grey) {
  return write_file(path, header("P5", width, height, 255),
                    reinterpret_cast<const char*>(grey.data()), grey.size());
}

bool write_pgm16(const std::string& path, int width, int height,
                 const std::vector<std::uint16_t>& values) {
  std::vector<char> big_endian(values.size() * 2);
  for (std::size_t i = 0; i < values.size(); ++i) {
    big_endian[2 * i] = static_cast<char>(values[i] >> 8);
    big_endian[2 * i + 1] = static_cast<char>(values[i] & 0xff);
  }
  return write_file(path, header("P5", width, height, 65535), big_endian.data(), big_endian.size());
}

}  // namespace helmsman::camtool
