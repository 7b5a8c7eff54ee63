// `gopla dataset show`: one picture of a generated sample -- the RGB image,
// the depth (colour-mapped, with its scale), the instances with their class
// names, the scene points from above coloured by the ground-truth affordance
// with the ground-truth pose, the same points projected into the RGB image,
// and the plans, subsets and instructions as text.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "dataset_folder.hpp"

namespace gopla::app {

struct SheetOptions {
  // The plan whose affordance colours the points; none: the maximum over the plans.
  std::optional<std::size_t> plan;
};

struct Sheet {
  cv::Mat image;  // BGR, kSheetWidth x kSheetHeight
  // Scene points that project into the image, and those of them that land on
  // a pixel of their own instance in instances.png: a check that the support
  // frame, the camera pose and the labels agree.
  long projected = 0, on_own_instance = 0;
  // The same over the points of objects only (not the support): a small
  // shift of the transform keeps table points on the table, not these.
  long object_projected = 0, object_on_own_instance = 0;
};

inline constexpr int kSheetWidth = 1920;
inline constexpr int kSheetHeight = 1384;

// Reads the sample's files (scene, points.pcd, object.pcd) and draws the sheet.
// InputError naming the file when one is missing or inconsistent.
[[nodiscard]] Sheet draw_sample_sheet(const DatasetSample& sample, const SheetOptions& options = {});

// Writes the sheet as PNG; Error when it cannot be written.
void write_sheet(const Sheet& sheet, const std::filesystem::path& file);

}  // namespace gopla::app
