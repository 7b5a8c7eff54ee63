// The object being placed, as an ObjectModel: the request's own when the
// caller loaded it, else read from its mesh file or built from its category.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "gopla/types/mesh.hpp"
#include "gopla/types/request.hpp"

namespace gopla::placement {

// The request's model (gopla::place() loads it once per request); without one
// (a pipeline run without place()), the object loaded here, afresh each call:
// nothing is cached behind the caller's back. A request object naming an
// existing file (or with a mesh extension) is a mesh file; anything else is a
// category of the procedural library. Throws InputError naming the file or
// listing the categories.
[[nodiscard]] std::shared_ptr<const ObjectModel> object_model_for(const Request& request);

}  // namespace gopla::placement

namespace gopla::placement {

// `count` of the model's surface samples, farthest-point sampled (all when it
// has fewer): the object cloud the guidance costs transform (paper: 512).
[[nodiscard]] Eigen::Matrix3Xf object_points(const ObjectModel& model, Eigen::Index count);

}  // namespace gopla::placement
