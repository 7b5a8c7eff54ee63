// Pictures and clouds of a placement result, for people: the annotated RGB
// image (--viz) and the scene with affordance colours and the placed object (--ply).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gopla/place/placer.hpp"

namespace gopla::app {

// Draws the detections (boxes, ids, classes), the plans, the affordance heat
// map, the k-means centres, the candidates' footprints and the chosen pose's
// box over the scene's RGB image (grey depth where it has none); `footer`
// lines (a benchmark's verdict) at the bottom. Throws InputError when the
// result holds no scene, Error when the file cannot be written.
void write_placement_image(const PlaceResult& result, const std::filesystem::path& file,
                           const std::vector<std::string>& footer = {});

// Writes a PLY point cloud in the camera frame: the scene (its colours), the
// affordance points (heat colours, `affordance` field) and the placed object's
// surface (green), with a `part` field (0 scene, 1 affordance, 2 object).
void write_placement_cloud(const PlaceResult& result, const std::filesystem::path& file);

// The result JSON to `json_file` (standard output when empty), and the picture
// and cloud when their files are named.
void write_placement_outputs(const PlaceResult& result, const std::string& json_file,
                             const std::string& image_file, const std::string& cloud_file);

// Timings, plans and the outcome, a line each, on standard error.
void print_placement_summary(const PlaceResult& result);

}  // namespace gopla::app
