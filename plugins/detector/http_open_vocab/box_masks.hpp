// Boxes of an image -> instance ids of the scene's points and pixels: the
// support's inliers become instance 1, each box's object points 2, 3, ...
#pragma once

#include <vector>

#include "gopla/detectors/height_band.hpp"
#include "gopla/types/scene.hpp"
#include "protocol.hpp"

namespace gopla::plugins::http_open_vocab {

struct MaskOptions {
  detectors::HeightBand band;  // the support's band and the objects' heights
  // m: a box keeps only its points within this of its object's depth (the
  // median camera depth of the pixels no other box claims): not the background.
  double depth_range = 0.3;
};

// Labels `scene` (support fitted, image the size the boxes refer to): points
// within band.distance_threshold of the plane -> 1; each point above it whose pixel
// lies in boxes -> the box whose object depth is nearest its depth (box k ->
// instance k + 2), if within depth_range. Sets the image mask,
// support_instance = 1 and the classes from the labels.
void label_boxes(Scene& scene, const std::vector<BoxDetection>& boxes, const MaskOptions& options);

}  // namespace gopla::plugins::http_open_vocab
