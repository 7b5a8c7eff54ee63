// Mesh files through assimp, PLY writing, object models, mesh folders; the
// YCB scans of the shared data; bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <tuple>

#include <cstdlib>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/object_loading.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("gopla-mesh-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  [[nodiscard]] fs::path operator/(const std::string& name) const { return path_ / name; }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

const char* kCubeObj =
    "mtllib missing.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "usemtl skin\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

std::vector<std::string> warnings;
void collect(const std::string& message) {
  warnings.push_back(message);
}

TEST(LoadMesh, ObjQuadsTriangulatedAndAMissingMaterialIsAWarning) {
  TempDir dir;
  write(dir / "cube.obj", kCubeObj);
  warnings.clear();
  const Mesh cube = load_mesh(dir / "cube.obj", collect);
  EXPECT_EQ(cube.faces.cols(), 12);
  EXPECT_EQ(cube.vertices.cols(), 8);
  EXPECT_TRUE(cube.is_closed());
  EXPECT_NEAR(signed_volume(cube), 1.0, 1e-6);
  EXPECT_NEAR(cube.surface_area(), 6.0, 1e-6);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("missing.mtl"), std::string::npos);
  EXPECT_NE(warnings[0].find("cube.obj"), std::string::npos);
}

TEST(LoadMesh, StlAndColouredPly) {
  TempDir dir;
  write(dir / "tet.stl",
        "solid t\n"
        "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
        "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
        "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
        "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
        "endsolid t\n");
  const Mesh tet = load_mesh(dir / "tet.stl");
  EXPECT_EQ(tet.faces.cols(), 4);
  EXPECT_EQ(tet.vertices.cols(), 4);  // welded by position
  EXPECT_TRUE(tet.is_closed());
  EXPECT_NEAR(signed_volume(tet), 1.0 / 6.0, 1e-6);

  write(dir / "tri.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n"
        "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n");
  const Mesh tri = load_mesh(dir / "tri.ply");
  ASSERT_EQ(tri.vertex_rgb.cols(), 3);
  EXPECT_EQ(tri.vertex_rgb.col(0), (Eigen::Matrix<std::uint8_t, 3, 1>(255, 0, 0)));
  EXPECT_EQ(tri.vertex_rgb.col(2), (Eigen::Matrix<std::uint8_t, 3, 1>(0, 0, 255)));
}

TEST(SaveMeshPly, RoundTripKeepsGeometryColoursAndClosedness) {
  TempDir dir;
  for (const char* category : {"mug", "laptop", "pencil"}) {
    const Mesh original = make_procedural_mesh(category, 5);
    save_mesh_ply(original, dir / "out.ply");
    const Mesh back = load_mesh(dir / "out.ply");
    SCOPED_TRACE(category);
    EXPECT_EQ(back.faces.cols(), original.faces.cols());
    EXPECT_EQ(back.vertices.cols(), original.vertices.cols());
    EXPECT_TRUE(back.bounds().isApprox(original.bounds(), 1e-6f));
    EXPECT_NEAR(back.surface_area(), original.surface_area(), 1e-6 * original.surface_area());
    EXPECT_NEAR(signed_volume(back), signed_volume(original), 1e-6 * signed_volume(original));
    EXPECT_EQ(back.is_closed(), original.is_closed());
    ASSERT_EQ(back.vertex_rgb.cols(), back.vertices.cols());
    // The same multiset of colours (assimp may reorder vertices).
    auto histogram = [](const Mesh& m) {
      std::map<int, int> h;
      for (Eigen::Index i = 0; i < m.vertex_rgb.cols(); ++i) {
        ++h[(m.vertex_rgb(0, i) << 16) | (m.vertex_rgb(1, i) << 8) | m.vertex_rgb(2, i)];
      }
      return h;
    };
    EXPECT_EQ(histogram(back), histogram(original));
  }
  EXPECT_THROW(save_mesh_ply(make_box_mesh(Eigen::Vector3f::Ones()), dir / "no" / "such" / "dir.ply"), Error);
}

TEST(LoadMesh, BadInputNamesTheFile) {
  TempDir dir;
  auto expect_input_error = [](const fs::path& file, const std::string& words) {
    try {
      (void)load_mesh(file, [](const std::string&) {});
      ADD_FAILURE() << file << ": no exception";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(file.string()), std::string::npos) << message;
      EXPECT_NE(message.find(words), std::string::npos) << message;
    }
  };
  expect_input_error(dir / "absent.obj", "no such");
  write(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_input_error(dir / "points.obj", "no triangle");
  write(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  expect_input_error(dir / "lines.obj", "");
  write(dir / "empty.stl", "");
  expect_input_error(dir / "empty.stl", "");
  std::mt19937 engine(3);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(engine());
  write(dir / "garbage.ply", garbage);
  expect_input_error(dir / "garbage.ply", "");
  write(dir / "garbage.stl", garbage);
  expect_input_error(dir / "garbage.stl", "");
  write(dir / "garbage.obj", garbage);
  expect_input_error(dir / "garbage.obj", "");
  write(dir / "mesh.unknownformat", "v 0 0 0\n");
  expect_input_error(dir / "mesh.unknownformat", "unsupported");
  expect_input_error(dir.path(), "not a regular file");
  write(dir / "bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  expect_input_error(dir / "bad_index.obj", "");
  // A binary PLY face naming vertex 12320772 of 3: assimp's later steps read
  // out of bounds unless its validation runs first (found by fuzz_mesh).
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  const std::int32_t face[3] = {12320772, 1, 2};
  ply.push_back(3);
  ply.append(reinterpret_cast<const char*>(face), sizeof face);
  write(dir / "far_index.ply", ply);
  expect_input_error(dir / "far_index.ply", "is out of range");
  // A face of no vertex made assimp's triangulation abort the process (fuzz_mesh).
  write(dir / "empty_face.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n");
  expect_input_error(dir / "empty_face.ply", "face 1 of mesh 0 has no vertex");
}

// A PLY header is a promise assimp allocates for: a 300-byte file declaring
// 10^9 vertices took 24 GB before this check.
TEST(LoadMesh, DeclaredElementsAreBoundedBeforeReading) {
  TempDir dir;
  const std::string ply_head = "ply\nformat ascii 1.0\nelement vertex ";
  const std::string ply_tail =
      "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  auto message_of = [](const fs::path& file) -> std::string {
    try {
      (void)load_mesh(file, [](const std::string&) {});
    } catch (const InputError& e) {
      return e.what();
    }
    return "no exception";
  };
  write(dir / "bomb.ply", ply_head + "1000000000" + ply_tail);
  const std::string bomb = message_of(dir / "bomb.ply");
  EXPECT_NE(bomb.find("bomb.ply:3: element 'vertex': 1000000000 is more than the 10000000"),
            std::string::npos)
      << bomb;
  EXPECT_NE(bomb.find("GOPLA_MAX_MESH_ELEMENTS"), std::string::npos) << bomb;
  // Within the limit but more than the file holds: refused by size.
  write(dir / "short.ply", ply_head + "5000000" + ply_tail);
  EXPECT_NE(message_of(dir / "short.ply").find("truncated?"), std::string::npos)
      << message_of(dir / "short.ply");
  // Only the PLY header grammar passes: a property line with binary bytes in
  // it made assimp reserve 15 GB (found by fuzz_mesh).
  write(dir / "binary_header.ply", ply_head + "3\nproperty uchar gre\x03\x00\x01" + ply_tail);
  EXPECT_NE(message_of(dir / "binary_header.ply").find("binary_header.ply:4: a control byte in the PLY header"),
            std::string::npos)
      << message_of(dir / "binary_header.ply");
  // "ply0" and three lines kept assimp busy for minutes (fuzz_mesh).
  write(dir / "slow.ply", "ply0\nformat ascii 1.0\nelement vertex 8\npropeply\nfro\xb3\xff\xff\xff");
  EXPECT_NE(message_of(dir / "slow.ply").find("slow.ply:1: 'ply0': expected 'ply' as the first line"),
            std::string::npos)
      << message_of(dir / "slow.ply");
  write(dir / "unknown.ply", ply_head + "3\nproperty float x y" + ply_tail);
  EXPECT_NE(message_of(dir / "unknown.ply").find("expected property TYPE NAME"), std::string::npos)
      << message_of(dir / "unknown.ply");
  // The same header in binary needs 12 bytes a vertex.
  write(dir / "binary.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n" +
            std::string(100, '\0'));
  EXPECT_NE(message_of(dir / "binary.ply").find("at least 12000 bytes"), std::string::npos)
      << message_of(dir / "binary.ply");
  // The limit is the user's to raise; the honest file still loads.
  write(dir / "triangle.ply", ply_head + "3" + ply_tail);
  ::setenv("GOPLA_MAX_MESH_ELEMENTS", "2", 1);
  EXPECT_NE(message_of(dir / "triangle.ply").find("3 is more than the 2 vertices"), std::string::npos)
      << message_of(dir / "triangle.ply");
  ::setenv("GOPLA_MAX_MESH_ELEMENTS", "many", 1);
  EXPECT_NE(message_of(dir / "triangle.ply").find("GOPLA_MAX_MESH_ELEMENTS='many': expected a positive"),
            std::string::npos)
      << message_of(dir / "triangle.ply");
  ::unsetenv("GOPLA_MAX_MESH_ELEMENTS");
  EXPECT_EQ(load_mesh(dir / "triangle.ply", [](const std::string&) {}).faces.cols(), 1);
  // A file larger than the byte limit is not read at all.
  ::setenv("GOPLA_MAX_MESH_BYTES", "100", 1);
  EXPECT_NE(message_of(dir / "triangle.ply").find("more than the 100 bytes a mesh file may have"),
            std::string::npos)
      << message_of(dir / "triangle.ply");
  ::unsetenv("GOPLA_MAX_MESH_BYTES");
}

// The object to place in the wrong unit: refused when absurd, a warning when doubtful.
TEST(ObjectModel, SizesOutsideAnObjectsAreRefusedOrWarned) {
  TempDir dir;
  auto cube = [&](const std::string& name, double side) {
    std::string obj;
    for (int i = 0; i < 8; ++i) {
      obj += "v " + std::to_string((i & 1) * side) + " " + std::to_string(((i >> 1) & 1) * side) + " " +
             std::to_string(((i >> 2) & 1) * side) + "\n";
    }
    obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 2 4 8 6\nf 4 3 7 8\nf 3 1 5 7\n";
    write(dir / name, obj);
    return (dir / name).string();
  };
  for (const auto& [name, side, words] :
       {std::tuple{"speck.obj", 0.0001, "0.1 mm across, outside the 1 mm to 20 m"},
        std::tuple{"millimetres.obj", 95.0,
                   "95 m across, outside the 1 mm to 20 m gopla places (a mesh in "
                   "millimetres? gopla reads metres)"}}) {
    try {
      (void)load_object_model(cube(name, side));
      ADD_FAILURE() << name << ": no exception";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
  ::testing::internal::CaptureStderr();
  const auto small = load_object_model(cube("bead.obj", 0.003));
  const auto mug = load_object_model(cube("box.obj", 0.08));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("bead.obj: the object is 3 mm across"), std::string::npos) << err;
  EXPECT_EQ(err.find("box.obj"), std::string::npos) << err;
  EXPECT_NEAR(mug->size().maxCoeff(), 0.08, 1e-6);
  EXPECT_NEAR(small->size().maxCoeff(), 0.003, 1e-6);
}

TEST(ObjectModel, RestsOnTheGroundWithSurfaceSamples) {
  Mesh cube = make_box_mesh(Eigen::Vector3f(0.1f, 0.2f, 0.3f));
  cube.vertices.colwise() += Eigen::Vector3f(1, 2, 3);
  const ObjectModel model = make_object_model(cube, "box", "test", 512, 4);
  EXPECT_EQ(model.category, "box");
  EXPECT_EQ(model.source, "test");
  const Eigen::AlignedBox3f box = model.mesh.bounds();
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3f(-0.05f, -0.1f, 0), 1e-5f));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3f(0.05f, 0.1f, 0.3f), 1e-5f));
  ASSERT_EQ(model.surface.cols(), 512);
  ASSERT_EQ(model.normals.cols(), 512);
  const Eigen::AlignedBox3f loose(box.min().array() - 1e-6f, box.max().array() + 1e-6f);
  for (Eigen::Index i = 0; i < 512; ++i) EXPECT_TRUE(loose.contains(model.surface.col(i)));
  EXPECT_TRUE(model.size().isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f), 1e-5f));
  EXPECT_THROW((void)make_object_model(Mesh{}, "x", "y"), InputError);
}

TEST(MeshLibrary, FoldersServeTheirCategoriesProceduralTheRest) {
  TempDir dir;
  for (const auto& [category, seed, file] :
       {std::tuple{"cup", 1, "cup/a/model.ply"}, std::tuple{"cup", 2, "cup/b/model.ply"},
        std::tuple{"bowl", 1, "salad_bowl/mesh.ply"}}) {
    const fs::path path = dir.path() / "lib" / file;
    fs::create_directories(path.parent_path());
    save_mesh_ply(make_procedural_mesh(category, static_cast<std::uint64_t>(seed)), path);
  }
  write(dir / "lib" / "cup" / "readme.txt", "not a mesh");
  MeshLibrary library;
  library.add_folder(dir / "lib");
  EXPECT_EQ(library.file_count("cup"), 2u);
  EXPECT_EQ(library.file_count("salad bowl"), 1u);
  EXPECT_EQ(library.file_count("mug"), 0u);
  EXPECT_TRUE(library.has("salad bowl"));
  EXPECT_TRUE(library.has("mug"));
  const auto names = library.categories();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::count(names.begin(), names.end(), "cup"), 1);

  const ObjectModel even = library.model("cup", 4);
  const ObjectModel odd = library.model("cup", 5);
  EXPECT_NE(even.source.find((fs::path("a") / "model.ply").string()), std::string::npos) << even.source;
  EXPECT_NE(odd.source.find((fs::path("b") / "model.ply").string()), std::string::npos) << odd.source;
  EXPECT_EQ(even.surface.cols(), 512);
  EXPECT_NEAR(even.mesh.bounds().min().z(), 0.0f, 1e-6f);

  const ObjectModel mug = library.model("mug", 3, 128);
  EXPECT_EQ(mug.source, "procedural:mug:3");
  EXPECT_EQ(mug.surface.cols(), 128);
  EXPECT_TRUE(mug.mesh.vertices.isApprox(make_procedural_mesh("mug", 3).vertices));

  EXPECT_THROW((void)library.model("hoverboard", 1), InputError);
  MeshLibrary folders_only(false);
  folders_only.add_folder(dir / "lib");
  EXPECT_FALSE(folders_only.has("mug"));
  EXPECT_THROW((void)folders_only.model("mug", 1), InputError);
  EXPECT_THROW(folders_only.add_folder(dir / "absent"), InputError);
  fs::create_directories(dir / "empty" / "cup");
  EXPECT_THROW(folders_only.add_folder(dir / "empty"), InputError);
}

// --- the YCB scans of the shared data --------------------------------------

fs::path ycb_root() {
  return fs::path(GOPLA_SHARED_DATA) / "meshes" / "ycb";
}

long count_lines_starting(const fs::path& file, const std::string& prefix) {
  std::ifstream in(file);
  std::string line;
  long n = 0;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

TEST(YcbMeshes, AllLoadWithAWarningInMetresAndSample) {
  if (!fs::is_directory(ycb_root())) GTEST_SKIP() << "shared data absent: " << ycb_root();
  int loaded = 0;
  for (const char* name :
       {"mug", "bowl", "plate_circle", "fork", "knife", "spoon", "teacup", "dish_soup", "orange", "pear"}) {
    SCOPED_TRACE(name);
    const fs::path file = ycb_root() / name / "mesh.obj";
    warnings.clear();
    const Mesh mesh = load_mesh(file, collect);
    ++loaded;
    ASSERT_EQ(warnings.size(), 1u);  // the material library the OBJ names is not shipped
    EXPECT_NE(warnings[0].find(".mtl"), std::string::npos);
    EXPECT_EQ(mesh.faces.cols(), count_lines_starting(file, "f "));
    EXPECT_GT(mesh.vertices.cols(), 4000);
    const Eigen::Vector3f size = mesh.bounds().sizes();
    EXPECT_GE(size.maxCoeff(), 0.02f) << size.transpose();
    EXPECT_LE(size.maxCoeff(), 0.40f) << size.transpose();
    EXPECT_GE(size.minCoeff(), 0.005f) << size.transpose();
    const ObjectModel model = make_object_model(mesh, name, file.string(), 512, 1);
    ASSERT_EQ(model.surface.cols(), 512);
    EXPECT_TRUE(model.surface.allFinite());
    EXPECT_NEAR(model.mesh.bounds().min().z(), 0.0f, 1e-6f);
    const Eigen::AlignedBox3f box(model.mesh.bounds().min().array() - 1e-6f,
                                  model.mesh.bounds().max().array() + 1e-6f);
    for (Eigen::Index i = 0; i < 512; ++i) {
      EXPECT_TRUE(box.contains(model.surface.col(i))) << model.surface.col(i).transpose();
    }
  }
  EXPECT_EQ(loaded, 10);
}

TEST(YcbMeshes, ProceduralRangesCoverTheScans) {
  if (!fs::is_directory(ycb_root())) GTEST_SKIP() << "shared data absent: " << ycb_root();
  // (scan, category, swap x and y: the scans lay cutlery along x, the library along y)
  const std::tuple<const char*, const char*, bool> pairs[] = {
      {"mug", "mug", false},  {"teacup", "teacup", false}, {"bowl", "bowl", false},
      {"fork", "fork", true}, {"knife", "knife", true},    {"spoon", "spoon", true}};
  for (const auto& [scan, category, swap] : pairs) {
    Eigen::Vector3f size =
        load_mesh(ycb_root() / scan / "mesh.obj", [](const std::string&) {}).bounds().sizes();
    if (swap) std::swap(size.x(), size.y());
    const SizeRange range = procedural_size_range(category);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(size[k], 0.9f * range.min[k]) << scan << " axis " << k;
      EXPECT_LE(size[k], 1.1f * range.max[k]) << scan << " axis " << k;
    }
  }
}

TEST(YcbMeshes, TheFolderServesAsALibrary) {
  if (!fs::is_directory(ycb_root())) GTEST_SKIP() << "shared data absent: " << ycb_root();
  MeshLibrary library(true, [](const std::string&) {});
  library.add_folder(ycb_root());
  EXPECT_EQ(library.file_count("mug"), 1u);
  EXPECT_EQ(library.file_count("plate circle"), 1u);
  const ObjectModel mug = library.model("mug", 0);
  EXPECT_NE(mug.source.find("mesh.obj"), std::string::npos);
  EXPECT_EQ(mug.surface.cols(), 512);
  EXPECT_EQ(library.model("laptop", 0).source, "procedural:laptop:0");
}

}  // namespace
}  // namespace gopla::geometry
