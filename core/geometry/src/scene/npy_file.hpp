// Private: a NumPy .npy file of float32 depth in metres (HxW, C order), as
// numpy.save writes it. Debian ships no C++ reader of the format; its header
// is a short Python dict literal, read strictly here.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gopla::geometry::detail {

// The values, row-major. Throws InputError naming the file unless it is a
// version 1-3 .npy of dtype '<f4' (or '<f8', narrowed), not Fortran-ordered,
// of shape (height, width), holding all its data.
[[nodiscard]] std::vector<float> read_npy_depth(const std::filesystem::path& file, int width, int height,
                                                const std::string& against);

}  // namespace gopla::geometry::detail
