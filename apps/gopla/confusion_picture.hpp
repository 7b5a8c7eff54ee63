// `gopla bench --confusion FILE.png`: the confusion of the real frames'
// true classes (rows) with the names the pipeline gave them (columns, with
// "object" for unnamed and "(not found)" for objects the segmentation
// missed), one panel per pipeline that names objects. Cells are shaded by
// their share of the row and carry the count.
#pragma once

#include <filesystem>
#include <vector>

#include "gopla/evaluation/runner.hpp"

namespace gopla::app {

// Returns the number of panels drawn (0: no pipeline has recognition scores,
// and nothing is written). Throws Error naming the file when it cannot be written.
std::size_t write_confusion_picture(const std::vector<evaluation::PipelineRun>& runs,
                                    const std::filesystem::path& file);

}  // namespace gopla::app
