// Payload encodings of the HTTP plugins: base64 and images as PNG data URLs.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gopla/types/image.hpp"

namespace gopla::http {

[[nodiscard]] std::string base64_encode(const std::uint8_t* data, std::size_t size);
[[nodiscard]] std::string base64_encode(std::string_view data);
// Throws InputError on characters outside the alphabet.
[[nodiscard]] std::vector<std::uint8_t> base64_decode(std::string_view text);

// "data:image/png;base64,..." of an 8-bit RGB (3 channels) or grey image. Throws Error if encoding fails.
[[nodiscard]] std::string png_data_url(const RgbImage& image);

}  // namespace gopla::http
