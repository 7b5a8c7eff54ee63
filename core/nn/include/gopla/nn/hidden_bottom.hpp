// A training augmentation of the recogniser: the same object seen with its
// lower part hidden. On a cluttered desk a robot sees the objects behind
// others, or standing on them, from their middle up; the generator's clutter
// hides a bottom far less often (lowest visible point of the objects found:
// median 1.0 cm above the table on generated scenes, 2.9 cm on the real
// frames, docs/results.md). The options are HiddenBottom (training.hpp).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/footprint.hpp"
#include "gopla/nn/training.hpp"

namespace gopla::nn {

// `views` of one scene followed by their cut copies (same id and category).
// `points` and `colours` are the scene's instance_points / instance_colours
// (support frame) the views were described from; `sample` names the scene.
[[nodiscard]] std::vector<ObjectView> with_hidden_bottoms(std::vector<ObjectView> views,
                                                          const std::map<int, Eigen::Matrix3Xd>& points,
                                                          const std::map<int, geometry::RgbPoints>& colours,
                                                          const HiddenBottom& how, const std::string& sample);

}  // namespace gopla::nn
