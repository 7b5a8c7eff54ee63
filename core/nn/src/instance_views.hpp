// The recogniser's training examples: every labelled object a generated
// scene shows, as the shape descriptor of its visible points (its
// ground-truth mask in the rendered depth, in the fitted support frame) and
// its category. Read from the scene directory of each sample.
#pragma once

#include <string>
#include <vector>

#include "gopla/nn/training.hpp"
#include "training_data.hpp"

namespace gopla::nn {

using InstanceView = ObjectView;

// The objects of a sample's ground-truth masks with at least `min_points`
// visible points, and their hidden-bottom copies when `how` asks for them.
[[nodiscard]] std::vector<InstanceView> truth_views(const std::filesystem::path& sample_dir, int min_points,
                                                    const HiddenBottom& how = {});

// Per sample of `data`, its objects from `views` (one made per reader;
// unset: truth_views), followed by its truth_views when `with_masks` and
// `views` is set, using `threads` readers. InputError naming the
// sample's folder when its scene cannot be read.
[[nodiscard]] std::vector<std::vector<InstanceView>> read_instance_views(
    const TrainingData& data, int min_points, int threads = 1, const std::function<ObjectViews()>& views = {},
    const HiddenBottom& how = {}, bool with_masks = false);

}  // namespace gopla::nn
