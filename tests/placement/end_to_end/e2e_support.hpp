// Shared pieces of the end-to-end tests: rendered layouts on disk, one placer
// for the offline pipeline, and independent checks of a result.
#pragma once

#include <filesystem>
#include <string>

#include "gopla/geometry/layout.hpp"
#include "gopla/place/placer.hpp"

namespace gopla_testing {

namespace fs = std::filesystem;

// A layout (YAML text) rendered and written as a scene directory under the temp folder.
struct RenderedScene {
  fs::path dir;
  gopla::geometry::RenderedLayout layout;
};
RenderedScene render_scene(const std::string& name, const std::string& layout_yaml);

// The offline pipeline (pipelines/gopla-offline.yaml), loaded once per process.
gopla::Placer& offline_placer();

gopla::PlaceResult place(const fs::path& scene, const std::string& object, const std::string& instruction);

// Angle (degrees, in [0, 180]) between the placed object's direction from the
// anchor and the relation's direction, in the support frame.
double direction_error_degrees(const gopla::PlaceResult& result, int anchor_id, gopla::Relation relation);

// Minimum distance (m) of the placed object's mesh to the layout's meshes
// (FCL; the table left out): 0 when they touch or overlap.
double clearance_to_layout(const gopla::PlaceResult& result, const RenderedScene& scene);

// Does the placed object, sampled densely, come within `tolerance` of a scene
// cloud point other than the support (the paper's collision criterion)?
bool collides_with_cloud(const gopla::PlaceResult& result, double tolerance = 0.01);

}  // namespace gopla_testing
