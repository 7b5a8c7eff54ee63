#include "gopla/evaluation/colour_naming.hpp"

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include "gopla/geometry/colour_names.hpp"
#include "gopla/kernel/error.hpp"
#include "yaml_file.hpp"

namespace gopla::evaluation {

std::map<std::string, ColourAnnotation> read_colour_annotations(const std::filesystem::path& file) {
  using detail::yaml_at;
  const YAML::Node root = detail::load_yaml_file(file, "colour annotation file");
  if (!root.IsMap() || !root["gopla_colour_annotations"] || !root["frames"] || !root["frames"].IsMap())
    throw InputError(file.string() +
                     ":1:1: error: a colour annotation file needs 'gopla_colour_annotations: 1' and "
                     "'frames' (a map of frame -> {instance id: [colours]})");
  if (root["gopla_colour_annotations"].as<std::string>() != "1")
    throw InputError(yaml_at(file, root["gopla_colour_annotations"]) + "unsupported format version " +
                     root["gopla_colour_annotations"].as<std::string>() + " (this build reads 1)");
  const std::vector<std::string>& palette = geometry::colour_palette();
  std::map<std::string, ColourAnnotation> out;
  for (const auto& frame : root["frames"]) {
    const std::string name = frame.first.as<std::string>();
    if (!frame.second.IsMap())
      throw InputError(yaml_at(file, frame.second) + "frame '" + name +
                       "' needs a map {instance id: [colours]}");
    ColourAnnotation& annotation = out[name];
    for (const auto& instance : frame.second) {
      int id = 0;
      try {
        id = instance.first.as<int>();
      } catch (const YAML::Exception&) {
        throw InputError(yaml_at(file, instance.first) + "an instance id is an integer (PCD label / 10)");
      }
      if (!instance.second.IsSequence() || instance.second.size() == 0)
        throw InputError(yaml_at(file, instance.second) + "instance " + std::to_string(id) +
                         " needs a non-empty list of colour names, main first");
      std::vector<std::string>& names = annotation[id];
      for (const auto& colour : instance.second) {
        const std::string c = colour.IsScalar() ? colour.Scalar() : std::string{};
        if (std::find(palette.begin(), palette.end(), c) == palette.end())
          throw InputError(yaml_at(file, colour) + "'" + c +
                           "' is not a palette colour (red, orange, yellow, green, blue, purple, pink, "
                           "brown, black, white, grey)");
        names.push_back(c);
      }
    }
  }
  return out;
}

ColourScore score_colours(const SegmentationScore& segmentation, const ColourAnnotation& annotation,
                          const Detections& detections) {
  ColourScore out;
  for (const ObjectMatch& m : segmentation.matches) {
    const auto truth = annotation.find(m.truth);
    if (truth == annotation.end()) continue;
    NamedColour n;
    n.id = m.truth;
    n.truth = truth->second;
    const Detection* d = m.predicted != 0 && m.iou >= 0.5 ? detections.find(m.predicted) : nullptr;
    if (d != nullptr) {
      n.found = true;
      n.predicted = d->colour;
      n.main = !d->colour.empty() && d->colour == n.truth.front();
      n.accepted = std::find(n.truth.begin(), n.truth.end(), d->colour) != n.truth.end();
    }
    out.objects.push_back(std::move(n));
  }
  return out;
}

void ColourSummary::add(const ColourScore& score) {
  for (const NamedColour& n : score.objects) {
    ++objects;
    if (!n.found) continue;
    ++found;
    main += n.main ? 1 : 0;
    accepted += n.accepted ? 1 : 0;
    ++confusion[n.truth.front()][n.predicted];
  }
}

}  // namespace gopla::evaluation
