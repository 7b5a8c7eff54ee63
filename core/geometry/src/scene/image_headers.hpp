// Private: an image file's declared size, read from its header before it is
// decoded (a small file may declare 20000x20000 pixels and decode into
// gigabytes).
#pragma once

#include <filesystem>
#include <string>

namespace gopla::geometry::detail {

// Throws InputError unless `file` is a PNG whose IHDR says width x height;
// `against` names what gave the expected size ("camera.yaml").
void check_png_size(const std::filesystem::path& file, int width, int height, const std::string& against);

// The same for a TIFF file (its first image's ImageWidth and ImageLength).
void check_tiff_size(const std::filesystem::path& file, int width, int height, const std::string& against);

}  // namespace gopla::geometry::detail
