// The reference arrangement the model is asked to copy (the paper's
// multi-modal goal): a picture of how the objects should stand, sent beside
// the set-of-mark image of the scene.
#pragma once

#include <filesystem>

#include "gopla/types/image.hpp"

namespace gopla::plugins::openai {

// An image file (PNG, JPEG, ...) or a scene folder holding rgb.png (a
// generated sample, a `gopla scene render` output), scaled so that its longer
// side is at most `max_side`. InputError naming the path when it cannot be read.
[[nodiscard]] RgbImage load_reference_image(const std::filesystem::path& path, int max_side);

}  // namespace gopla::plugins::openai
