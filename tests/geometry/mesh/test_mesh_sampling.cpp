// Area-weighted surface sampling: uniform over area, on the surface, deterministic.
#include <gtest/gtest.h>

#include <cmath>

#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

// A 1 x 2 rectangle in z = 0 split unevenly into four triangles around an
// off-centre point: areas 0.15, 0.2, 0.85, 0.8.
Mesh uneven_rectangle() {
  Mesh m;
  m.vertices.resize(3, 5);
  m.vertices << 0, 1, 1, 0, 0.8f,  //
      0, 0, 2, 2, 0.3f,            //
      0, 0, 0, 0, 0;
  m.faces.resize(3, 4);
  m.faces << 0, 1, 2, 3,  //
      1, 2, 3, 0,         //
      4, 4, 4, 4;
  return m;
}

TEST(SampleSurface, FractionPerTriangleFollowsArea) {
  const Mesh m = uneven_rectangle();
  const Eigen::Index n = 200000;
  const SurfaceSamples s = sample_surface(m, n, 5);
  ASSERT_EQ(s.points.cols(), n);
  double counts[4] = {0, 0, 0, 0};
  for (const int f : s.faces) counts[f] += 1;
  const double areas[4] = {0.15, 0.2, 0.85, 0.8};
  for (int f = 0; f < 4; ++f) {
    const double p = areas[f] / 2.0;
    const double sigma = std::sqrt(p * (1 - p) / static_cast<double>(n));
    EXPECT_NEAR(counts[f] / static_cast<double>(n), p, 5 * sigma) << "triangle " << f;
  }
}

TEST(SampleSurface, UniformOverTheRectangle) {
  // Chi-square over a 10 x 20 grid of equal cells: 199 degrees of freedom
  // (mean 199, sd 20); 300 is five sd above.
  const Eigen::Index n = 200000;
  const SurfaceSamples s = sample_surface(uneven_rectangle(), n, 9);
  std::vector<double> cells(200, 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3f p = s.points.col(i);
    ASSERT_GE(p.x(), -1e-6f);
    ASSERT_LE(p.x(), 1 + 1e-6f);
    ASSERT_GE(p.y(), -1e-6f);
    ASSERT_LE(p.y(), 2 + 1e-6f);
    ASSERT_EQ(p.z(), 0.0f);
    const int cx = std::min(9, static_cast<int>(p.x() * 10));
    const int cy = std::min(19, static_cast<int>(p.y() * 10));
    cells[static_cast<std::size_t>(cy * 10 + cx)] += 1;
  }
  const double expected = static_cast<double>(n) / 200;
  double chi2 = 0;
  for (const double c : cells) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 300.0);
  EXPECT_NEAR(s.points.row(0).mean(), 0.5, 0.005);
  EXPECT_NEAR(s.points.row(1).mean(), 1.0, 0.01);
}

TEST(SampleSurface, NormalsAreFaceNormals) {
  const SurfaceSamples s = sample_surface(uneven_rectangle(), 1000, 1);
  for (Eigen::Index i = 0; i < 1000; ++i) EXPECT_NEAR(s.normals(2, i), 1.0f, 1e-6f);
  // On a closed sphere the normals point outwards and the points lie on it.
  const Mesh sphere = make_sphere_mesh(0.05f, 64);
  const SurfaceSamples t = sample_surface(sphere, 2000, 2);
  for (Eigen::Index i = 0; i < 2000; ++i) {
    const Eigen::Vector3f p = t.points.col(i);
    EXPECT_GT(p.normalized().dot(t.normals.col(i)), 0.99f);
    EXPECT_NEAR(p.norm(), 0.05f, 0.05f * (1 - std::cos(3.14159f / 32)) + 1e-6f);
  }
}

TEST(SampleSurface, DeterministicFromTheSeed) {
  const Mesh mug = make_procedural_mesh("mug", 1);
  const SurfaceSamples a = sample_surface(mug, 512, 77);
  const SurfaceSamples b = sample_surface(mug, 512, 77);
  const SurfaceSamples c = sample_surface(mug, 512, 78);
  EXPECT_TRUE(a.points == b.points);
  EXPECT_TRUE(a.normals == b.normals);
  EXPECT_FALSE(a.points == c.points);
}

TEST(SampleSurface, RejectsEmptyAndFlatMeshes) {
  EXPECT_THROW((void)sample_surface(Mesh{}, 10), InputError);
  Mesh degenerate;
  degenerate.vertices = Eigen::Matrix3Xf::Zero(3, 3);
  degenerate.faces.resize(3, 1);
  degenerate.faces << 0, 1, 2;
  EXPECT_THROW((void)sample_surface(degenerate, 10), InputError);
  EXPECT_EQ(sample_surface(uneven_rectangle(), 0).points.cols(), 0);
}

}  // namespace
}  // namespace gopla::geometry
