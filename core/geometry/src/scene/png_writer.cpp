#include "scene/png_writer.hpp"

#include <png.h>

#include <bit>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <string>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry::detail {

namespace {

void write_png(const std::filesystem::path& file, const void* pixels, int width, int height, int channels,
               int bit_depth) {
  const std::unique_ptr<FILE, int (*)(FILE*)> out(std::fopen(file.c_str(), "wb"), &std::fclose);
  if (!out) throw Error(file.string() + ": cannot write the image");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw Error(file.string() + ": cannot start the PNG encoder");
  }
  // libpng reports errors by longjmp: nothing with a destructor is created below this point.
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    throw Error(file.string() + ": cannot write the image");
  }
  png_init_io(png, out.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth,
               channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  if (bit_depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);  // PNG is big-endian
  const std::size_t row_bytes = static_cast<std::size_t>(width) * channels * (bit_depth / 8);
  const auto* bytes = static_cast<const png_byte*>(pixels);
  for (int r = 0; r < height; ++r) png_write_row(png, bytes + static_cast<std::size_t>(r) * row_bytes);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  if (std::ferror(out.get()) != 0) throw Error(file.string() + ": cannot write the image");
}

}  // namespace

void write_png_8(const std::filesystem::path& file, const std::uint8_t* pixels, int width, int height,
                 int channels) {
  write_png(file, pixels, width, height, channels, 8);
}

void write_png_16(const std::filesystem::path& file, const std::uint16_t* pixels, int width, int height) {
  write_png(file, pixels, width, height, 1, 16);
}

}  // namespace gopla::geometry::detail
