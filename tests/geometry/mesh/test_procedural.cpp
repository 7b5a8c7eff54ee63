// The procedural mesh library: every category builds, deterministically, in
// its size range, closed, outward, resting on z = 0; its ranges agree with
// data/categories.yaml.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

const std::uint64_t kSeeds[] = {0, 1, 2, 7, 42, 1234567, 0xDEADBEEFull};

TEST(Procedural, AtLeastThirtyCategoriesIncludingTheIssuesList) {
  const auto names = procedural_categories();
  EXPECT_GE(names.size(), 30u);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  const std::set<std::string> have(names.begin(), names.end());
  for (const char* required :
       {"mug",          "cup",      "teacup",     "bowl",       "plate",  "saucer",    "bottle",
        "can",          "jar",      "cereal box", "box",        "book",   "notebook",  "laptop",
        "monitor",      "keyboard", "mouse",      "phone",      "tablet", "pen",       "pencil",
        "spoon",        "fork",     "knife",      "lamp",       "vase",   "plant pot", "remote",
        "glasses case", "clock",    "tissue box", "toothbrush", "soap"}) {
    EXPECT_TRUE(have.count(required)) << required;
  }
}

TEST(Procedural, EveryCategoryBuildsInRangeClosedOutwardAndOnTheGround) {
  for (const std::string& name : procedural_categories()) {
    const ProceduralCategory& info = procedural_category(name);
    ASSERT_TRUE((info.size.min.array() > 0).all() && (info.size.min.array() <= info.size.max.array()).all())
        << name;
    for (const std::uint64_t seed : kSeeds) {
      const Mesh mesh = make_procedural_mesh(name, seed);
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      ASSERT_FALSE(mesh.empty());
      ASSERT_TRUE(mesh.vertices.allFinite());
      ASSERT_GE(mesh.faces.minCoeff(), 0);
      ASSERT_LT(mesh.faces.maxCoeff(), mesh.vertices.cols());
      EXPECT_TRUE(mesh.vertex_rgb.cols() == 0 || mesh.vertex_rgb.cols() == mesh.vertices.cols());
      const Eigen::AlignedBox3f box = mesh.bounds();
      const Eigen::Vector3f size = box.sizes();
      EXPECT_TRUE(info.size.contains(size))
          << "size " << size.transpose() << " not in [" << info.size.min.transpose() << "] .. ["
          << info.size.max.transpose() << "]";
      EXPECT_NEAR(box.min().z(), 0.0f, 1e-6f);
      EXPECT_NEAR(box.min().x() + box.max().x(), 0.0f, 1e-5f);
      EXPECT_NEAR(box.min().y() + box.max().y(), 0.0f, 1e-5f);
      if (info.closed) {
        EXPECT_TRUE(mesh.is_closed());
      }
      // Outward faces: positive enclosed volume, of the order of the bounding
      // box's (overlapping parts count twice).
      const double volume = signed_volume(mesh);
      EXPECT_GT(volume, 0.0);
      EXPECT_LT(volume, 1.5 * static_cast<double>(size.prod()));
      EXPECT_LT(mesh.faces.cols(), 40000) << "keep assets light for rendering";
    }
  }
}

TEST(Procedural, DeterministicPerSeedAndVariedAcrossSeeds) {
  for (const std::string& name : procedural_categories()) {
    const Mesh a = make_procedural_mesh(name, 11);
    const Mesh b = make_procedural_mesh(name, 11);
    ASSERT_EQ(a.vertices.cols(), b.vertices.cols()) << name;
    EXPECT_TRUE(a.vertices == b.vertices) << name;
    EXPECT_TRUE(a.faces == b.faces) << name;
    EXPECT_TRUE(a.vertex_rgb == b.vertex_rgb) << name;
    // Another seed gives another instance (size or shape).
    bool differs = false;
    for (const std::uint64_t seed : {12, 13, 14}) {
      const Mesh c = make_procedural_mesh(name, seed);
      differs = differs || c.vertices.cols() != a.vertices.cols() || !c.vertices.isApprox(a.vertices, 1e-4f);
    }
    EXPECT_TRUE(differs) << name;
  }
}

TEST(Procedural, SizesSpreadOverTheRange) {
  // Over many seeds the mug diameters are not all the same (the range is used).
  float lo = 1, hi = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const float y = make_procedural_mesh("mug", seed).bounds().sizes().y();
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  EXPECT_GT(hi - lo, 0.008f);
}

TEST(Procedural, MugHasAHandleOnPlusX) {
  const Mesh mug = make_procedural_mesh("mug", 3);
  const Eigen::Vector3f size = mug.bounds().sizes();
  EXPECT_GT(size.x() - size.y(), 0.015f);  // the handle sticks out along +x
  // The body is hollow: no vertex near its axis (x = min x + radius) at mid height.
  const float axis_x = mug.bounds().min().x() + 0.5f * size.y();
  int near_axis = 0;
  for (Eigen::Index i = 0; i < mug.vertices.cols(); ++i) {
    const Eigen::Vector3f v = mug.vertices.col(i);
    if (std::abs(v.z() - 0.5f * size.z()) < 0.2f * size.z() && std::hypot(v.x() - axis_x, v.y()) < 0.01f)
      ++near_axis;
  }
  EXPECT_EQ(near_axis, 0);
  // ...and the enclosed volume is that of a wall, far below the full cylinder's.
  const double r = 0.5 * size.y();
  EXPECT_LT(signed_volume(mug), 0.6 * 3.14159 * r * r * size.z());
}

TEST(Procedural, UnknownCategoryListsTheKnownOnes) {
  try {
    (void)make_procedural_mesh("hoverboard", 1);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("hoverboard"), std::string::npos);
    EXPECT_NE(message.find("mug"), std::string::npos);
    EXPECT_NE(message.find("wine glass"), std::string::npos);
  }
  EXPECT_THROW((void)procedural_size_range("hoverboard"), InputError);
  EXPECT_FALSE(is_procedural_category("hoverboard"));
}

TEST(Procedural, RangesLieWithinTheCategoryTable) {
  const std::filesystem::path file = std::filesystem::path(GOPLA_SOURCE_DIR) / "data" / "categories.yaml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  const YAML::Node categories = YAML::LoadFile(file.string())["categories"];
  ASSERT_TRUE(categories.IsMap());
  for (const std::string& name : procedural_categories()) {
    const YAML::Node entry = categories[name];
    ASSERT_TRUE(entry.IsMap()) << "procedural category '" << name << "' is not in " << file;
    const auto lo = entry["size_min"].as<std::vector<float>>();
    const auto hi = entry["size_max"].as<std::vector<float>>();
    const SizeRange range = procedural_size_range(name);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(range.min[k], lo[static_cast<std::size_t>(k)] - 1e-6f) << name << " axis " << k;
      EXPECT_LE(range.max[k], hi[static_cast<std::size_t>(k)] + 1e-6f) << name << " axis " << k;
    }
  }
}

TEST(Primitives, ClosedOutwardWithTheRightVolume) {
  const Mesh cube = make_box_mesh(Eigen::Vector3f(0.1f, 0.2f, 0.3f));
  EXPECT_TRUE(cube.is_closed());
  EXPECT_NEAR(signed_volume(cube), 0.006, 1e-9);
  EXPECT_NEAR(cube.surface_area(), 2 * (0.02 + 0.03 + 0.06), 1e-7);

  const Mesh sphere = make_sphere_mesh(0.1f, 128);
  EXPECT_TRUE(sphere.is_closed());
  EXPECT_NEAR(signed_volume(sphere), 4.0 / 3.0 * M_PI * 1e-3, 2e-5);  // inscribed: slightly less
  EXPECT_LT(signed_volume(sphere), 4.0 / 3.0 * M_PI * 1e-3);

  const Mesh cylinder = make_cylinder_mesh(0.05f, 0.2f, 64);
  EXPECT_TRUE(cylinder.is_closed());
  EXPECT_NEAR(signed_volume(cylinder), M_PI * 0.0025 * 0.2, 2e-5);
  EXPECT_NEAR(cylinder.bounds().min().z(), 0.0f, 1e-7f);

  // A cone by revolution: volume pi r^2 h / 3.
  const Mesh cone = make_lathe_mesh({{0, 0}, {0.1f, 0}, {0, 0.3f}}, 256);
  EXPECT_TRUE(cone.is_closed());
  EXPECT_NEAR(signed_volume(cone), M_PI * 0.01 * 0.3 / 3, 1e-5);
  EXPECT_THROW((void)make_lathe_mesh({{0.1f, 0}, {0.1f, 1}, {0, 1}}, 8), InputError);
}

}  // namespace
}  // namespace gopla::geometry
