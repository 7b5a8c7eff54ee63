// Sample folders: the rendered scene, the full layout, the labels as JSON and
// the labelled clouds as PCD.
#include "gopla/datagen/sample_io.hpp"

#include <fstream>

#include "gopla/geometry/cloud_io.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::datagen {

nlohmann::json sample_json(const GeneratedSample& sample, const GenerationJob& job,
                           const std::string& pipeline) {
  nlohmann::json j = sample_to_json(sample.sample);
  j["gopla_sample"] = 1;
  j["index"] = job.index;
  j["job_seed"] = job.seed;
  j["attempt"] = job.attempt;
  j["pipeline"] = pipeline;
  const geometry::LayoutCamera& c = sample.full_layout.camera;
  j["camera"] = {{"eye", {c.eye.x(), c.eye.y(), c.eye.z()}},
                 {"target", {c.target.x(), c.target.y(), c.target.z()}},
                 {"width", c.intrinsics.width},
                 {"height", c.intrinsics.height},
                 {"fx", c.intrinsics.fx},
                 {"fy", c.intrinsics.fy}};
  j["scene_objects"] = sample.sample.layout.objects.size();
  j["history"] = sample.history;
  if (!sample.refinement.is_null()) j["refinement"] = sample.refinement;
  return j;
}

nlohmann::json write_sample(const GeneratedSample& generated, const GenerationJob& job,
                            const std::string& pipeline, const std::filesystem::path& directory) {
  const Sample& s = generated.sample;
  std::filesystem::create_directories(directory);
  geometry::write_scene(s.scene, directory);
  geometry::write_layout(generated.full_layout, directory / "layout.yaml");

  PointCloud points;
  points.xyz = s.scene_points;
  points.instance = s.scene_instances;
  for (std::size_t k = 0; k < s.affordance.size(); ++k)
    points.set_field("affordance_" + std::to_string(k), s.affordance[k].cast<float>());
  geometry::write_point_cloud(points, directory / "points.pcd", geometry::CloudEncoding::Binary);
  PointCloud object;
  object.xyz = s.object_points;
  geometry::write_point_cloud(object, directory / "object.pcd", geometry::CloudEncoding::Binary);

  // sample.json last: a folder with it is complete (the generator also renames the folder into place).
  std::ofstream out(directory / "sample.json", std::ios::binary);
  nlohmann::json labels = sample_json(generated, job, pipeline);
  out << labels.dump(1) << '\n';
  if (!out) throw Error("cannot write " + (directory / "sample.json").string());
  return labels;
}

nlohmann::json read_sample_json(const std::filesystem::path& directory) {
  const std::filesystem::path file = directory / "sample.json";
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string() +
                     ": cannot read the sample (is this a sample folder of a gopla data set?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file.string() + ": invalid JSON: " + e.what());
  }
}

Sample read_sample(const std::filesystem::path& directory) {
  return sample_from_json(read_sample_json(directory), (directory / "sample.json").string());
}

}  // namespace gopla::datagen
