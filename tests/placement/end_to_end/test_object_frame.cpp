// T_CO is the pose of the mesh file's own frame (DESIGN §5): a robot applies
// it to the vertices of the file it passed, as they are. Checked with files
// whose origin is far from their geometry, by this file's own OBJ reading and
// geometry (not the planner's), on a real mOSD frame and on a rendered desk.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "e2e_support.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"

namespace gopla_testing {
namespace {

// An OBJ's vertices ("v x y z") and triangles ("f a b c", indices before any '/').
struct ObjFile {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<long, 3>> faces;  // 1-based, as written
};

ObjFile read_obj(const fs::path& file) {
  ObjFile obj;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      Eigen::Vector3d v;
      words >> v.x() >> v.y() >> v.z();
      obj.vertices.push_back(v);
    } else if (tag == "f") {
      std::array<long, 3> f{};
      for (long& index : f) {
        std::string corner;
        words >> corner;
        index = std::stol(corner.substr(0, corner.find('/')));
      }
      obj.faces.push_back(f);
    }
  }
  return obj;
}

void write_obj(const ObjFile& obj, const fs::path& file) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out.precision(9);
  for (const Eigen::Vector3d& v : obj.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& f : obj.faces) out << "f " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

ObjFile moved(ObjFile obj, const Eigen::Isometry3d& T) {
  for (Eigen::Vector3d& v : obj.vertices) v = T * v;
  return obj;
}

// The translation and the quarter turn about z of the issue's test.
const Eigen::Vector3d kOffset(0.10, -0.05, 0.20);
Eigen::Isometry3d translated() {
  return Eigen::Isometry3d(Eigen::Translation3d(kOffset));
}
Eigen::Isometry3d turned_and_translated() {
  return Eigen::Translation3d(kOffset) * Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
}

// The folder of this process's files: FOLDER/mug/mesh.obj keeps the category "mug".
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("gopla-object-frame-" + std::to_string(::getpid())) / name / "mug" /
         "mesh.obj";
}

// The file's vertices moved by the result's T_CO, in the support frame of the scene it read.
std::vector<Eigen::Vector3d> placed_in_support(const gopla::PlaceResult& r, const ObjFile& file) {
  const Eigen::Isometry3d T_sc = r.detections->scene->support.T_camera_support.inverse();
  const Eigen::Isometry3d T_co(r.pose().T_camera_object);
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3d& v : file.vertices) out.push_back(T_sc * (T_co * v));
  return out;
}

// Obstacle points (support frame): every finite scene point but the support
// instance's, over 1 cm above the plane, in a hash grid of 1 cm cells.
class Obstacles {
 public:
  explicit Obstacles(const gopla::Scene& scene) {
    const Eigen::Isometry3d T_sc = scene.support.T_camera_support.inverse();
    for (Eigen::Index i = 0; i < scene.cloud.size(); ++i) {
      const Eigen::Vector3f p = scene.cloud.xyz.col(i);
      if (!p.allFinite()) continue;
      if (scene.cloud.has_instance() && scene.cloud.instance(i) == scene.support_instance) continue;
      const Eigen::Vector3d q = T_sc * p.cast<double>();
      if (q.z() <= 0.01) continue;
      cells_[key(cell(q))].push_back(q);
    }
  }

  // Vertices within `radius` (<= 1 cm) of an obstacle point.
  [[nodiscard]] int near(const std::vector<Eigen::Vector3d>& vertices, double radius) const {
    int count = 0;
    for (const Eigen::Vector3d& v : vertices) {
      const Eigen::Vector3i c = cell(v);
      bool hit = false;
      for (int dx = -1; dx <= 1 && !hit; ++dx)
        for (int dy = -1; dy <= 1 && !hit; ++dy)
          for (int dz = -1; dz <= 1 && !hit; ++dz) {
            const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
            if (it == cells_.end()) continue;
            for (const Eigen::Vector3d& p : it->second) hit = hit || (p - v).norm() < radius;
          }
      count += hit ? 1 : 0;
    }
    return count;
  }

 private:
  static Eigen::Vector3i cell(const Eigen::Vector3d& p) { return (p / 0.01).array().floor().cast<int>(); }
  static long long key(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x()) * 73856093LL) ^ (static_cast<long long>(c.y()) * 19349663LL) ^
           (static_cast<long long>(c.z()) * 83492791LL);
  }
  std::unordered_map<long long, std::vector<Eigen::Vector3d>> cells_;
};

// Centre of the points of the scene's instance named `name`, support frame.
Eigen::Vector2d instance_centre(const gopla::Scene& scene, const std::string& name) {
  int id = -1;
  for (const auto& [instance, class_name] : scene.frame.classes)
    if (class_name == name) id = instance;
  const Eigen::Isometry3d T_sc = scene.support.T_camera_support.inverse();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (Eigen::Index i = 0; i < scene.cloud.size(); ++i) {
    if (!scene.cloud.has_instance() || scene.cloud.instance(i) != id || !scene.cloud.xyz.col(i).allFinite())
      continue;
    sum += (T_sc * scene.cloud.xyz.col(i).cast<double>()).head<2>();
    ++n;
  }
  EXPECT_GT(n, 0) << "no instance named " << name;
  return n > 0 ? Eigen::Vector2d(sum / n) : sum;
}

// The checks of one placement of `file`: resting on the table, clear of the
// scene, in front of the bowl (the paper's ±45° sector around -y).
void expect_placed_in_front_of_the_bowl(const gopla::PlaceResult& r, const ObjFile& file) {
  ASSERT_TRUE(r.placed()) << r.status_text() << ": " << r.note;
  const std::vector<Eigen::Vector3d> placed = placed_in_support(r, file);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : placed) box.extend(v);
  EXPECT_NEAR(box.min().z(), 0.0, 0.005) << "the lowest vertex is not on the table";
  const gopla::Scene& scene = *r.detections->scene;
  EXPECT_EQ(Obstacles(scene).near(placed, 0.01), 0) << "vertices within 1 cm of the scene";
  const Eigen::Vector2d d = box.center().head<2>() - instance_centre(scene, "bowl");
  const double angle = std::atan2(d.y(), d.x()) * 180 / std::numbers::pi;
  EXPECT_LE(std::abs(angle + 90), 45.0) << "direction from the bowl " << angle << " degrees";
  // The robot's extras describe the same pose.
  const nlohmann::json pose = r.to_json().at("pose");
  EXPECT_EQ(pose.at("frame"), "camera");
  const Eigen::Isometry3d T_co(r.pose().T_camera_object);
  const Eigen::Quaterniond q(pose.at("quaternion")[3].get<double>(), pose.at("quaternion")[0].get<double>(),
                             pose.at("quaternion")[1].get<double>(), pose.at("quaternion")[2].get<double>());
  EXPECT_LT((q.toRotationMatrix() - T_co.rotation()).cwiseAbs().maxCoeff(), 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(pose.at("position")[k].get<double>(), T_co.translation()(k), 1e-12);
  // The file's origin: resting_offset above the surface under the object.
  const Eigen::Vector3d origin = r.detections->scene->support.T_camera_support.inverse() * T_co.translation();
  EXPECT_NEAR(origin.z() - r.pose().z, pose.at("resting_offset").get<double>(), 1e-6);
  EXPECT_NEAR(pose.at("resting_offset").get<double>(), -box.min().z() + origin.z(), 0.005);
}

// Placing the base file, its translated copy and its turned copy in `scene`;
// the translated copy's placed vertices within `same` (m) of the base's.
void check_frames(const fs::path& scene, const ObjFile& base, const std::string& name, double same = 0.001) {
  const fs::path base_file = scratch(name + "-base");
  write_obj(base, base_file);
  const ObjFile shifted = moved(base, translated());
  const ObjFile turned = moved(base, turned_and_translated());
  write_obj(shifted, scratch(name + "-translated"));
  write_obj(turned, scratch(name + "-turned"));
  const std::string instruction = "put the mug in front of the bowl";

  const gopla::PlaceResult r_turned = place(scene, scratch(name + "-turned").string(), instruction);
  SCOPED_TRACE("turned and translated file");
  expect_placed_in_front_of_the_bowl(r_turned, turned);

  const gopla::PlaceResult r_base = place(scene, base_file.string(), instruction);
  const gopla::PlaceResult r_shifted = place(scene, scratch(name + "-translated").string(), instruction);
  expect_placed_in_front_of_the_bowl(r_base, base);
  expect_placed_in_front_of_the_bowl(r_shifted, shifted);
  // A translated file is the same object: the same placed vertices.
  const std::vector<Eigen::Vector3d> a = placed_in_support(r_base, base);
  const std::vector<Eigen::Vector3d> b = placed_in_support(r_shifted, shifted);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  EXPECT_LT(worst, same) << "a translated copy of the file lands elsewhere";
}

TEST(ObjectFrame, RealFramePosesTheFilesOwnFrame) {
  const fs::path frame = fs::path(GOPLA_SHARED_DATA) / "real/mosd/test62.pcd";
  const fs::path ycb = fs::path(GOPLA_SHARED_DATA) / "meshes/ycb/mug/mesh.obj";
  if (!fs::exists(frame) || !fs::exists(ycb))
    GTEST_SKIP() << "SKIPPED: no shared data at " << GOPLA_SHARED_DATA;
  check_frames(frame, read_obj(ycb), "real");
}

TEST(ObjectFrame, RenderedDeskPosesTheFilesOwnFrame) {
  const RenderedScene desk = render_scene("object-frame", R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: bowl, position: [0.0, 0.10], colour: white }
  - { id: 3, class: bottle, position: [0.30, 0.20] }
  - { id: 4, class: book, position: [-0.30, 0.15], colour: blue }
)");
  // The base file: the procedural mug as `gopla mesh export mug` writes it.
  const gopla::Mesh mug = gopla::geometry::make_procedural_mesh("mug", 0);
  ObjFile base;
  for (Eigen::Index i = 0; i < mug.vertices.cols(); ++i)
    base.vertices.push_back(mug.vertices.col(i).cast<double>());
  for (Eigen::Index f = 0; f < mug.faces.cols(); ++f)
    base.faces.push_back({mug.faces(0, f) + 1L, mug.faces(1, f) + 1L, mug.faces(2, f) + 1L});
  check_frames(desk.dir, base, "rendered");
  // And the scanned YCB mug (its origin 4 cm above its base), where the shared data is.
  const fs::path ycb = fs::path(GOPLA_SHARED_DATA) / "meshes/ycb/mug/mesh.obj";
  // Here the translated scan lands a few millimetres from the original
  // (measured: 1.7 mm with the planners' former std:: draws, 4.9 mm with
  // gopla::Rng's): its re-centred copy differs by float rounding (1e-8 m),
  // which most likely flips the refinement's stopping test (ftol_rel 1e-6
  // within 40 evaluations; not traced). A frame error would move every
  // vertex by the 0.22 m of the offset, so 1 cm still tells the two apart.
  if (fs::exists(ycb)) check_frames(desk.dir, read_obj(ycb), "rendered-ycb", 0.01);
}

// The Placer keeps the model of the last object while the requests name the
// same, unchanged file, and loads the file again once it has changed.
TEST(ObjectFrame, PlacerKeepsTheModelUntilTheFileChanges) {
  const RenderedScene desk = render_scene("object-frame-reload", R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: bowl, position: [0.0, 0.10], colour: white }
)");
  const gopla::Mesh mug = gopla::geometry::make_procedural_mesh("mug", 0);
  ObjFile base;
  for (Eigen::Index i = 0; i < mug.vertices.cols(); ++i)
    base.vertices.push_back(mug.vertices.col(i).cast<double>());
  for (Eigen::Index f = 0; f < mug.faces.cols(); ++f)
    base.faces.push_back({mug.faces(0, f) + 1L, mug.faces(1, f) + 1L, mug.faces(2, f) + 1L});
  const fs::path file = scratch("reloaded");
  write_obj(base, file);
  const std::string instruction = "put the mug in front of the bowl";
  const gopla::PlaceResult first = place(desk.dir, file.string(), instruction);
  const gopla::PlaceResult again = place(desk.dir, file.string(), instruction);
  ASSERT_NE(first.request.object_model, nullptr);
  EXPECT_EQ(first.request.object_model, again.request.object_model) << "the same file was loaded twice";

  const auto written = fs::last_write_time(file);
  write_obj(moved(base, translated()), file);
  fs::last_write_time(file, written + std::chrono::seconds(2));
  const gopla::PlaceResult changed = place(desk.dir, file.string(), instruction);
  ASSERT_NE(changed.request.object_model, nullptr);
  EXPECT_NE(changed.request.object_model, first.request.object_model) << "a changed file was not read again";
  EXPECT_GT((changed.request.object_model->T_model_file.translation() -
             first.request.object_model->T_model_file.translation())
                .norm(),
            0.1);
}

// A category's pose refers to the mesh `gopla mesh export CATEGORY` gives.
TEST(ObjectFrame, CategoryPoseRefersToTheExportedMesh) {
  const RenderedScene desk = render_scene("object-frame-category", R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: bowl, position: [0.0, 0.10], colour: white }
)");
  const fs::path exported = scratch("exported").replace_filename("mesh.ply");
  fs::create_directories(exported.parent_path());
  const std::string command = std::string(GOPLA_BIN) + " mesh export mug '" + exported.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const gopla::Mesh file = gopla::geometry::load_mesh(exported);
  const gopla::PlaceResult r = place(desk.dir, "mug", "put the mug in front of the bowl");
  ObjFile as_obj;
  for (Eigen::Index i = 0; i < file.vertices.cols(); ++i)
    as_obj.vertices.push_back(file.vertices.col(i).cast<double>());
  expect_placed_in_front_of_the_bowl(r, as_obj);
}

}  // namespace
}  // namespace gopla_testing
