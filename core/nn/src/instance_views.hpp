// The recogniser's training examples: every labelled object a generated
// scene shows, as the shape descriptor of its visible points (its
// ground-truth mask in the rendered depth, in the fitted support frame) and
// its category. Read from the scene directory of each sample.
#pragma once

#include <string>
#include <vector>

#include "training_data.hpp"

namespace gopla::nn {

struct InstanceView {
  int id = 0;
  std::string category;
  long points = 0;  // visible points of the object
  std::vector<float> descriptor;
};

// Per sample of `data`, its objects with at least `min_points` visible
// points, using `threads` readers. InputError naming the sample's folder
// when its scene cannot be read.
[[nodiscard]] std::vector<std::vector<InstanceView>> read_instance_views(const TrainingData& data,
                                                                         int min_points, int threads = 1);

}  // namespace gopla::nn
