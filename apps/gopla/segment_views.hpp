// The recogniser's training objects as a detector sees them (`gopla train
// recogniser --segments PIPELINE`): the pipeline's detector run on each
// generated scene, its segments matched to the scene's ground-truth masks by
// the benchmark's Hungarian matching. A segment that overlaps one object at
// IoU >= 0.5 is that object's category; any other (a fragment, two objects
// merged) is nn::kNoObjectCategory.
#pragma once

#include <filesystem>

#include "gopla/kernel/registry.hpp"
#include "gopla/nn/training.hpp"

namespace gopla::app {

// One reader (a pipeline of its own); `registry` must outlive it. Throws
// InputError for a pipeline that does not load or has no detector.
[[nodiscard]] nn::ObjectViews segment_views(const Registry& registry, const std::filesystem::path& pipeline);

}  // namespace gopla::app
