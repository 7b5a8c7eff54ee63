#include "scene/image_headers.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry::detail {
namespace {

void check_declared(const std::filesystem::path& file, std::uint64_t w, std::uint64_t h, int width,
                    int height, const std::string& against) {
  if (w != static_cast<std::uint64_t>(width) || h != static_cast<std::uint64_t>(height)) {
    throw InputError(file.string() + ": the image is " + std::to_string(w) + "x" + std::to_string(h) + ", " +
                     against + " is " + std::to_string(width) + "x" + std::to_string(height));
  }
}

}  // namespace

void check_png_size(const std::filesystem::path& file, int width, int height, const std::string& against) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  static constexpr std::array<unsigned char, 8> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() < static_cast<std::streamsize>(head.size()) ||
      !std::equal(signature.begin(), signature.end(), head.begin()) ||
      std::string(head.begin() + 12, head.begin() + 16) != "IHDR") {
    throw InputError(file.string() + ": not a PNG file");
  }
  auto big_endian = [&](std::size_t at) {
    return (std::uint64_t{head[at]} << 24) | (std::uint64_t{head[at + 1]} << 16) |
           (std::uint64_t{head[at + 2]} << 8) | std::uint64_t{head[at + 3]};
  };
  check_declared(file, big_endian(16), big_endian(20), width, height, against);
}

void check_tiff_size(const std::filesystem::path& file, int width, int height, const std::string& against) {
  std::ifstream in(file, std::ios::binary);
  auto refuse = [&] { return InputError(file.string() + ": not a TIFF file (or not one gopla reads)"); };
  bool little = true;
  // n bytes at `at`, in the file's byte order.
  auto read = [&](std::uint64_t at, int n) -> std::uint64_t {
    std::array<unsigned char, 4> b{};
    in.clear();
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(b.data()), n);
    if (in.gcount() != n) throw refuse();
    std::uint64_t v = 0;
    for (int k = 0; k < n; ++k) v = (v << 8) | b[static_cast<std::size_t>(little ? n - 1 - k : k)];
    return v;
  };
  const std::uint64_t order = read(0, 2);
  if (order != 0x4949 && order != 0x4d4d) throw refuse();  // "II" or "MM"
  little = order == 0x4949;
  if (read(2, 2) != 42) throw refuse();  // classic TIFF (BigTIFF is not read)
  const std::uint64_t ifd = read(4, 4);
  const std::uint64_t entries = read(ifd, 2);
  std::uint64_t w = 0, h = 0;
  for (std::uint64_t e = 0; e < entries; ++e) {
    const std::uint64_t at = ifd + 2 + e * 12;
    const std::uint64_t tag = read(at, 2), type = read(at + 2, 2);
    if (tag != 256 && tag != 257) continue;                                     // ImageWidth, ImageLength
    const std::uint64_t value = type == 3 ? read(at + 8, 2) : read(at + 8, 4);  // SHORT or LONG
    (tag == 256 ? w : h) = value;
  }
  check_declared(file, w, h, width, height, against);
}

}  // namespace gopla::geometry::detail
