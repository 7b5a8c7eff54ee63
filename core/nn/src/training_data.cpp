// Reading generated samples for training (training_data.hpp).
#include "training_data.hpp"

#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "gopla/datagen/sample_io.hpp"
#include "gopla/geometry/cloud_io.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/types/relation.hpp"

namespace gopla::nn {

std::string hash_files(const std::vector<std::filesystem::path>& files) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot read");
    char c = 0;
    while (in.get(c)) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

namespace {

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read (not a `gopla datagen` data set?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": malformed JSON: " + e.what());
  }
}

TrainingSample read_training_sample(const std::filesystem::path& dir, std::uint64_t index) {
  TrainingSample s;
  s.index = index;
  s.dir = dir;
  datagen::Sample labels = datagen::read_sample(dir);
  s.plans = std::move(labels.plans);
  s.pose = {labels.pose_support.x(), labels.pose_support.y(), labels.pose_support.z()};
  s.object_category = std::move(labels.object_category);
  for (datagen::Instruction& i : labels.instructions) s.instructions.push_back(std::move(i.text));
  const PointCloud scene = geometry::read_point_cloud(dir / "points.pcd");
  if (scene.size() == 0) throw InputError((dir / "points.pcd").string() + ": no points");
  if (!scene.xyz.allFinite()) throw InputError((dir / "points.pcd").string() + ": a point is not finite");
  s.points = scene.xyz;
  s.instance.assign(static_cast<std::size_t>(scene.size()), 0);
  if (scene.has_instance())
    for (Eigen::Index i = 0; i < scene.size(); ++i)
      s.instance[static_cast<std::size_t>(i)] = scene.instance[i];
  for (const auto& [name, values] : scene.fields) {
    if (name == "affordance_0") s.label = values;
  }
  if (s.label.size() != scene.size())
    throw InputError((dir / "points.pcd").string() + ": no affordance_0 field (the label)");
  if (std::filesystem::exists(dir / "objects.yaml")) {
    s.classes = geometry::read_class_names(dir / "objects.yaml");
    s.classes.erase(geometry::read_support_instance(dir / "objects.yaml"));
  }
  const PointCloud object = geometry::read_point_cloud(dir / "object.pcd");
  if (object.size() == 0) throw InputError((dir / "object.pcd").string() + ": no points");
  s.object = object.xyz;
  return s;
}

}  // namespace

TrainingData read_training_data(const std::filesystem::path& dir, std::optional<int> limit, int threads) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": no such data set folder");
  const nlohmann::json index = read_json(dir / "index.json");
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> entries;
  try {
    for (const auto& e : index.at("entries")) {
      entries.emplace_back(e.at("index").get<std::uint64_t>(), dir / e.at("dir").get<std::string>());
      if (limit && static_cast<int>(entries.size()) >= *limit) break;
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError((dir / "index.json").string() + ": not a gopla data set index: " + e.what());
  }
  if (entries.empty()) throw InputError((dir / "index.json").string() + ": the data set has no samples");
  TrainingData data;
  data.hash = hash_files({dir / "dataset.json", dir / "index.json"});
  data.samples.resize(entries.size());
  std::vector<std::string> errors(entries.size());
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(entries.size())));
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      for (std::size_t i = static_cast<std::size_t>(w); i < entries.size();
           i += static_cast<std::size_t>(workers)) {
        try {
          data.samples[i] = read_training_sample(entries[i].second, entries[i].first);
        } catch (const std::exception& e) {
          errors[i] = e.what();
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw InputError(e);
  return data;
}

}  // namespace gopla::nn
