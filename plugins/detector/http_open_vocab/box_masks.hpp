// Boxes of an image -> instance ids of the scene's points and pixels: the
// support's inliers become instance 1, each box's object points 2, 3, ...
#pragma once

#include <vector>

#include "gopla/types/scene.hpp"
#include "protocol.hpp"

namespace gopla::open_vocab {

struct MaskOptions {
  double distance_threshold = 0.01;  // m: points this close to the plane are the support
  double min_height = 0.01;          // m: object points lie at least this high above the plane
  double max_height = 1.0;           // m: and at most this high
  // m: a box keeps only its points within this of its object's depth (the
  // median camera depth of the pixels no other box claims): not the background.
  double depth_range = 0.3;
};

// Labels `scene` (support fitted, image the size the boxes refer to): points
// within distance_threshold of the plane -> 1; each point above it whose pixel
// lies in boxes -> the box whose object depth is nearest its depth (box k ->
// instance k + 2), if within depth_range. Sets the image mask,
// support_instance = 1 and the classes from the labels.
void label_boxes(Scene& scene, const std::vector<BoxDetection>& boxes, const MaskOptions& options);

}  // namespace gopla::open_vocab
