#include "segment_views.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gopla/evaluation/segmentation.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/nn/hidden_bottom.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"

namespace gopla::app {

nn::ObjectViews segment_views(const Registry& registry, const std::filesystem::path& pipeline) {
  auto loaded = std::make_shared<Pipeline>(Pipeline::load_file(registry, pipeline, LoadOptions{}));
  return [loaded, pipeline](const std::filesystem::path& sample_dir, const nn::HiddenBottom& how) {
    Request request;
    request.scene = sample_dir;
    const RunResult run = loaded->run({{"request", Payload::make(request)}});
    const Payload* payload = run.find_type("gopla.Detections");
    if (payload == nullptr) throw InputError(pipeline.string() + ": the pipeline made no detections");
    const Detections& detections = payload->get<Detections>();
    if (!detections.scene) throw InputError(pipeline.string() + ": its detector keeps no scene (no masks)");
    const Scene& seen = *detections.scene;
    const Scene truth = geometry::read_scene(sample_dir);
    const std::vector<int> truth_ids = evaluation::object_ids(truth), seen_ids = evaluation::object_ids(seen);
    if (truth_ids.size() != seen_ids.size())
      throw InputError(sample_dir.string() + ": the detector's scene has " + std::to_string(seen_ids.size()) +
                       " points, the folder's " + std::to_string(truth_ids.size()));
    const evaluation::SegmentationScore score = evaluation::score_segmentation(truth_ids, seen_ids);
    std::map<int, std::string> category_of;  // segment -> the whole object it is
    for (const evaluation::ObjectMatch& m : score.matches) {
      const auto name = truth.frame.classes.find(m.truth);
      if (m.predicted != 0 && m.iou >= 0.5 && name != truth.frame.classes.end())
        category_of[m.predicted] = name->second;
    }
    std::vector<nn::ObjectView> out;
    const std::map<int, geometry::RgbPoints> colours = geometry::instance_colours(seen);
    const std::map<int, Eigen::Matrix3Xd> members = geometry::instance_points(seen);
    for (const auto& [id, points] : members) {
      if (points.cols() < 10) continue;
      nn::ObjectView v;
      v.id = id;
      const auto named = category_of.find(id);
      v.category = named != category_of.end() ? named->second : nn::kNoObjectCategory;
      v.points = static_cast<long>(points.cols());
      const auto coloured = colours.find(id);
      v.descriptor = geometry::object_descriptor(points.cast<float>(),
                                                 coloured != colours.end() ? &coloured->second : nullptr);
      out.push_back(std::move(v));
    }
    return nn::with_hidden_bottoms(std::move(out), members, colours, how, sample_dir.filename().string());
  };
}

}  // namespace gopla::app
