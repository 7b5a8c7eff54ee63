// PNG files of scene images, written with libpng directly: no row filter and
// zlib level 1. Measured on a generated sample's RGB + depth (640 x 480):
// 10.0 ms and 62 kB, against 20.5 ms and 74 kB through cv::imwrite at level 1,
// whose adaptive filter choice is most of its time. Lossless either way.
#pragma once

#include <cstdint>
#include <filesystem>

namespace gopla::geometry::detail {

// `pixels`: rows top to bottom, each width * channels samples, interleaved
// (RGB order for 3 channels); 16-bit samples in host order. Throws Error on failure.
void write_png_8(const std::filesystem::path& file, const std::uint8_t* pixels, int width, int height,
                 int channels);
void write_png_16(const std::filesystem::path& file, const std::uint16_t* pixels, int width, int height);

}  // namespace gopla::geometry::detail
