#include "instance_views.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <thread>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/nn/hidden_bottom.hpp"

namespace gopla::nn {

std::vector<InstanceView> truth_views(const std::filesystem::path& sample_dir, int min_points,
                                      const HiddenBottom& how) {
  const Scene scene = geometry::read_scene(sample_dir);
  std::vector<InstanceView> out;
  const std::map<int, geometry::RgbPoints> colours = geometry::instance_colours(scene);
  const std::map<int, Eigen::Matrix3Xd> members = geometry::instance_points(scene);
  for (const auto& [id, points] : members) {
    const auto name = scene.frame.classes.find(id);
    if (name == scene.frame.classes.end() || points.cols() < min_points) continue;
    InstanceView v;
    v.id = id;
    v.category = name->second;
    v.points = static_cast<long>(points.cols());
    const auto coloured = colours.find(id);
    v.descriptor = geometry::object_descriptor(points.cast<float>(),
                                               coloured != colours.end() ? &coloured->second : nullptr);
    out.push_back(std::move(v));
  }
  return with_hidden_bottoms(std::move(out), members, colours, how, sample_dir.filename().string());
}

std::vector<std::vector<InstanceView>> read_instance_views(const TrainingData& data, int min_points,
                                                           int threads,
                                                           const std::function<ObjectViews()>& views,
                                                           const HiddenBottom& how, bool with_masks) {
  const std::size_t n = data.samples.size();
  std::vector<std::vector<InstanceView>> out(n);
  std::vector<std::string> errors(n);
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      ObjectViews reader;
      try {
        reader = views ? views() : ObjectViews{};
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(w)] = e.what();
        return;
      }
      for (std::size_t i = static_cast<std::size_t>(w); i < n; i += static_cast<std::size_t>(workers)) {
        try {
          out[i] =
              reader ? reader(data.samples[i].dir, how) : truth_views(data.samples[i].dir, min_points, how);
          if (reader && with_masks) {
            std::vector<InstanceView> masks = truth_views(data.samples[i].dir, min_points, how);
            out[i].insert(out[i].end(), std::make_move_iterator(masks.begin()),
                          std::make_move_iterator(masks.end()));
          }
          std::erase_if(out[i], [&](const InstanceView& v) { return v.points < min_points; });
        } catch (const std::exception& e) {
          errors[i] = data.samples[i].dir.string() + ": " + e.what();
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw InputError(e);
  return out;
}

}  // namespace gopla::nn
