// Pictures and clouds of a placement result, for people: the annotated RGB
// image (--viz) and the scene with affordance colours and the placed object (--ply).
#pragma once

#include <filesystem>

#include "gopla/place/placer.hpp"

namespace gopla::app {

// Draws the detections (boxes, ids, classes), the plans, the affordance heat
// map, the k-means centres, the candidates' footprints and the chosen pose's
// box over the scene's RGB image (grey depth where it has none). Throws
// InputError when the result holds no scene, Error when the file cannot be written.
void write_placement_image(const PlaceResult& result, const std::filesystem::path& file);

// Writes a PLY point cloud in the camera frame: the scene (its colours), the
// affordance points (heat colours, `affordance` field) and the placed object's
// surface (green), with a `part` field (0 scene, 1 affordance, 2 object).
void write_placement_cloud(const PlaceResult& result, const std::filesystem::path& file);

}  // namespace gopla::app
