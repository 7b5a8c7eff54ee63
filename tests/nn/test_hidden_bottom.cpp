// The recogniser's hidden-bottom augmentation (gopla/nn/hidden_bottom.hpp):
// the copies keep the object's category and id, show only its upper part
// (their lowest point inside the asked share of its height), come out the
// same every run and differ between scenes, and none is made where too few
// points would remain.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/geometry/shape_descriptor.hpp"
#include "gopla/nn/hidden_bottom.hpp"

namespace gopla::nn {
namespace {

// The front face and the top of a 10 x 6 x 20 cm box on the support, 2 mm apart.
Eigen::Matrix3Xd box_points() {
  std::vector<Eigen::Vector3d> p;
  for (double x = -0.05; x < 0.05; x += 0.002) {
    for (double z = 0; z < 0.2; z += 0.002) p.emplace_back(x, -0.03, z);
    for (double y = -0.03; y < 0.03; y += 0.002) p.emplace_back(x, y, 0.2);
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = p[i];
  return out;
}

struct OneBox {
  std::map<int, Eigen::Matrix3Xd> points{{7, box_points()}};
  std::map<int, geometry::RgbPoints> colours;
  std::vector<ObjectView> views() const {
    ObjectView v;
    v.id = 7;
    v.category = "cereal box";
    v.points = static_cast<long>(points.at(7).cols());
    v.descriptor = geometry::object_descriptor(points.at(7).cast<float>(), nullptr);
    return {v};
  }
};

constexpr std::size_t kLowest = 6;  // shape descriptor entry: the lowest point's height

TEST(HiddenBottom, CopiesShowTheUpperPartOfTheSameObject) {
  const OneBox scene;
  HiddenBottom how;
  how.views = 3;
  how.seed = 1;
  const std::vector<ObjectView> out =
      with_hidden_bottoms(scene.views(), scene.points, scene.colours, how, "000001");
  ASSERT_EQ(out.size(), 4U);
  EXPECT_LT(out[0].descriptor[kLowest], 0.01F) << "the original comes first, unchanged";
  for (std::size_t k = 1; k < out.size(); ++k) {
    EXPECT_EQ(out[k].id, 7);
    EXPECT_EQ(out[k].category, "cereal box");
    EXPECT_LT(out[k].points, out[0].points);
    // The cut lies between 20 % and 60 % of the 20 cm height (2 % quantiles: a little slack).
    EXPECT_GT(out[k].descriptor[kLowest], 0.035F) << k;
    EXPECT_LT(out[k].descriptor[kLowest], 0.125F) << k;
    EXPECT_NEAR(out[k].descriptor[7], out[0].descriptor[7], 0.005) << "the top stays where it was";
  }
}

TEST(HiddenBottom, TheSameCutsEveryRunOthersForAnotherScene) {
  const OneBox scene;
  HiddenBottom how;
  how.views = 1;
  how.seed = 4;
  const auto a = with_hidden_bottoms(scene.views(), scene.points, scene.colours, how, "000001");
  const auto b = with_hidden_bottoms(scene.views(), scene.points, scene.colours, how, "000001");
  const auto c = with_hidden_bottoms(scene.views(), scene.points, scene.colours, how, "000002");
  ASSERT_EQ(a.size(), 2U);
  ASSERT_EQ(c.size(), 2U);
  EXPECT_EQ(a[1].descriptor, b[1].descriptor);
  EXPECT_NE(a[1].points, c[1].points);
}

TEST(HiddenBottom, NoCopiesWhenNotAskedOrTooFewPointsWouldRemain) {
  const OneBox scene;
  HiddenBottom how;
  EXPECT_EQ(with_hidden_bottoms(scene.views(), scene.points, scene.colours, how, "s").size(), 1U);
  how.views = 2;
  how.min_points = 100000;
  EXPECT_EQ(with_hidden_bottoms(scene.views(), scene.points, scene.colours, how, "s").size(), 1U);
  // A view whose points the scene does not hold gets no copy either.
  std::vector<ObjectView> stray = scene.views();
  stray[0].id = 9;
  how.min_points = 10;
  EXPECT_EQ(with_hidden_bottoms(stray, scene.points, scene.colours, how, "s").size(), 1U);
}

}  // namespace
}  // namespace gopla::nn
