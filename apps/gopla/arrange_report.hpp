// The picture and summary of a sequential arrangement (gopla arrange).
#pragma once

#include <filesystem>

#include "gopla/place/arrange.hpp"

namespace gopla::app {

// The final scene's RGB (grey depth where it has none) with every placed
// object outlined (its visible mask) and numbered by its step, and a legend
// naming the steps, the ones not placed with their reason. Throws Error when
// the file cannot be written.
void write_arrangement_image(const ArrangeResult& result, const std::filesystem::path& file);

// One line per step on standard error: number, id, outcome, pose or reason.
void print_arrangement_summary(const ArrangeResult& result);

}  // namespace gopla::app
