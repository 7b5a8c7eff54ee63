#include "scene/npy_file.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"

namespace gopla::geometry::detail {

std::vector<float> read_npy_depth(const std::filesystem::path& file, int width, int height,
                                  const std::string& against) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 10> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  if (in.gcount() != 10 || std::memcmp(head.data(), "\x93NUMPY", 6) != 0) {
    throw InputError(name + ": not a .npy file (numpy.save writes one)");
  }
  const int major = head[6];
  std::uint32_t header_length = 0;
  if (major == 1) {
    header_length = head[8] | (head[9] << 8);
  } else if (major == 2 || major == 3) {
    std::array<unsigned char, 2> more{};
    in.read(reinterpret_cast<char*>(more.data()), 2);
    header_length = head[8] | (head[9] << 8) | (more[0] << 16) | (static_cast<std::uint32_t>(more[1]) << 24);
  } else {
    throw InputError(name + ": .npy format version " + std::to_string(major) + " (gopla reads 1 to 3)");
  }
  if (header_length > 64 * 1024) throw InputError(name + ": the .npy header is too long");
  std::string header(header_length, '\0');
  in.read(header.data(), header_length);
  if (static_cast<std::uint32_t>(in.gcount()) != header_length)
    throw InputError(name + ": truncated .npy header");
  // {'descr': '<f4', 'fortran_order': False, 'shape': (480, 640), }
  static const std::regex descr(R"('descr'\s*:\s*'([<>|=]?)([fiu])(\d+)')");
  static const std::regex order(R"('fortran_order'\s*:\s*(True|False))");
  static const std::regex shape(R"('shape'\s*:\s*\(\s*(\d{1,9})\s*,\s*(\d{1,9})\s*,?\s*\))");
  std::smatch d, o, sh;
  if (!std::regex_search(header, d, descr) || !std::regex_search(header, o, order) ||
      !std::regex_search(header, sh, shape)) {
    throw InputError(name + ": the .npy header is not a 2-D array ('" + limits::excerpt(header, 80) + "')");
  }
  const bool big = d[1] == ">";
  const int bytes = std::stoi(d[3]);
  if (d[2] != "f" || (bytes != 4 && bytes != 8)) {
    throw InputError(name + ": depth as .npy must be float32 (or float64) metres, got dtype '" + d[1].str() +
                     d[2].str() + d[3].str() + "'");
  }
  if (o[1] == "True") throw InputError(name + ": a Fortran-ordered .npy (save a C-ordered array)");
  const std::uint64_t rows = std::stoull(sh[1]), cols = std::stoull(sh[2]);
  if (cols != static_cast<std::uint64_t>(width) || rows != static_cast<std::uint64_t>(height)) {
    throw InputError(name + ": the image is " + std::to_string(cols) + "x" + std::to_string(rows) + ", " +
                     against + " is " + std::to_string(width) + "x" + std::to_string(height));
  }
  const std::size_t count = static_cast<std::size_t>(rows * cols);
  std::vector<unsigned char> raw(count * static_cast<std::size_t>(bytes));
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
  if (static_cast<std::size_t>(in.gcount()) != raw.size()) throw InputError(name + ": truncated .npy data");
  const bool swap = big != (std::endian::native == std::endian::big);
  std::vector<float> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    unsigned char* p = raw.data() + i * static_cast<std::size_t>(bytes);
    if (swap) std::reverse(p, p + bytes);
    if (bytes == 4) {
      std::memcpy(&out[i], p, 4);
    } else {
      double v = 0;
      std::memcpy(&v, p, 8);
      out[i] = static_cast<float>(v);
    }
  }
  return out;
}

}  // namespace gopla::geometry::detail
