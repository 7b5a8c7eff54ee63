// TSDF from meshes against exact distance functions, and the analytic
// gradient of the trilinear interpolant against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/error.hpp"
#include "volume_test_meshes.hpp"

namespace gopla::geometry {
namespace {

using test::box_mesh;
using test::box_sdf;
using test::icosphere_mesh;

double clamp_band(double d, double t) {
  return std::clamp(d, -t, t);
}

TsdfGrid grid_around(float half_extent, float voxel, float truncation) {
  return TsdfGrid::covering(
      Eigen::AlignedBox3f(Eigen::Vector3f::Constant(-half_extent), Eigen::Vector3f::Constant(half_extent)),
      voxel, truncation);
}

TEST(TsdfGrid, RejectsBadParameters) {
  TsdfGrid grid;
  grid.voxel_size = 0;
  EXPECT_THROW(TsdfVolume{grid}, InputError);
  grid.voxel_size = -0.01f;
  EXPECT_THROW(TsdfVolume{grid}, InputError);
  grid.voxel_size = 0.01f;
  grid.truncation = 0.005f;  // less than a voxel
  EXPECT_THROW(TsdfVolume{grid}, InputError);
  grid.truncation = 0.03f;
  grid.dims = {64, 1, 64};
  EXPECT_THROW(TsdfVolume{grid}, InputError);
  grid.dims = {64, 64, 64};
  EXPECT_NO_THROW(TsdfVolume{grid});
  EXPECT_THROW(grid_around(0.1f, 0.0f, 0.03f), InputError);
}

TEST(TsdfGrid, CoveringSpansTheBox) {
  const TsdfGrid grid = grid_around(0.1f, 0.01f, 0.03f);
  EXPECT_EQ(grid.dims, Eigen::Vector3i(21, 21, 21));
  EXPECT_TRUE(grid.origin.isApprox(Eigen::Vector3f::Constant(-0.1f)));
}

TEST(TsdfFromMeshes, SphereMatchesExactDistance) {
  const float radius = 0.08f, voxel = 0.005f, truncation = 0.02f;
  const Eigen::Vector3f centre(0.011f, -0.007f, 0.013f);
  const Mesh sphere = icosphere_mesh(radius, 4);  // 5120 faces, faceting error < 0.1 mm
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.translation() = centre;
  const TsdfVolume volume = TsdfVolume::from_meshes(grid_around(0.12f, voxel, truncation), {sphere}, {pose});

  const TsdfGrid& g = volume.grid();
  int inside = 0, deep = 0;
  for (int k = 0; k < g.dims.z(); ++k) {
    for (int j = 0; j < g.dims.y(); ++j) {
      for (int i = 0; i < g.dims.x(); ++i) {
        const Eigen::Vector3f p = volume.position(i, j, k);
        const double exact = clamp_band((p - centre).norm() - radius, truncation);
        const float value = volume.values()[volume.index(i, j, k)];
        ASSERT_NEAR(value, exact, 0.5e-3) << "sample " << i << " " << j << " " << k;
        if (exact < -0.5e-3) {
          EXPECT_LT(value, 0);
        }
        if (exact < 0) ++inside;
        if ((p - centre).norm() - radius < -truncation - 0.5e-3) {  // beyond the band, faceting included
          ++deep;
          EXPECT_EQ(value, -truncation);
        }
      }
    }
  }
  EXPECT_GT(deep, 1000);  // the interior beyond the band is filled
  EXPECT_GT(inside, deep);

  // Interpolated values between samples, inside the band: within a voxel.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> offset(-0.1f, 0.1f);
  Eigen::Matrix3Xf points(3, 2000);
  for (Eigen::Index i = 0; i < points.cols(); ++i) points.col(i) << offset(rng), offset(rng), offset(rng);
  Eigen::VectorXf values;
  volume.query(points, values);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double exact = clamp_band((points.col(i) - centre).norm() - radius, truncation);
    EXPECT_LT(std::abs(values[i] - exact), voxel) << points.col(i).transpose();
  }
}

TEST(TsdfFromMeshes, RotatedBoxMatchesExactDistance) {
  const Eigen::Vector3f half(0.06f, 0.035f, 0.025f);
  const float voxel = 0.004f, truncation = 0.016f;
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() =
      (Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()))
          .toRotationMatrix();
  pose.translation() << 0.003f, -0.004f, 0.002f;
  const TsdfVolume volume =
      TsdfVolume::from_meshes(grid_around(0.1f, voxel, truncation), {box_mesh(half)}, {pose});
  const Eigen::Isometry3d inverse = pose.inverse().cast<double>();
  const TsdfGrid& g = volume.grid();
  for (int k = 0; k < g.dims.z(); ++k) {
    for (int j = 0; j < g.dims.y(); ++j) {
      for (int i = 0; i < g.dims.x(); ++i) {
        const Eigen::Vector3d p = inverse * volume.position(i, j, k).cast<double>();
        const double exact = clamp_band(box_sdf(p, half.cast<double>()), truncation);
        ASSERT_NEAR(volume.values()[volume.index(i, j, k)], exact, 1e-5)
            << "sample " << i << " " << j << " " << k;
      }
    }
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> offset(-0.09f, 0.09f);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3f q(offset(rng), offset(rng), offset(rng));
    const double exact = clamp_band(box_sdf(inverse * q.cast<double>(), half.cast<double>()), truncation);
    EXPECT_LT(std::abs(volume.value_at(q) - exact), voxel) << q.transpose();
  }
}

// Faces, edges and corners exactly on sample positions and grid lines: the
// vertical rays of the sign computation run along faces and through edges.
TEST(TsdfFromMeshes, GridAlignedBoxHasNoSignLeaks) {
  const Eigen::Vector3f half(0.04f, 0.02f, 0.03f);
  TsdfGrid grid;
  grid.voxel_size = 0.005f;
  grid.truncation = 0.015f;
  grid.origin = Eigen::Vector3f::Constant(-0.08f);
  grid.dims = {33, 33, 33};
  const TsdfVolume volume = TsdfVolume::from_meshes(grid, {box_mesh(half)}, {Eigen::Isometry3f::Identity()});
  for (int k = 0; k < grid.dims.z(); ++k) {
    for (int j = 0; j < grid.dims.y(); ++j) {
      for (int i = 0; i < grid.dims.x(); ++i) {
        const double exact = clamp_band(box_sdf(volume.position(i, j, k).cast<double>(), half.cast<double>()),
                                        grid.truncation);
        ASSERT_NEAR(volume.values()[volume.index(i, j, k)], exact, 1e-5)
            << "sample " << i << " " << j << " " << k;
      }
    }
  }
}

TEST(TsdfFromMeshes, UnionOfTwoMeshesIsTheMinimum) {
  const float voxel = 0.005f, truncation = 0.02f;
  const Mesh sphere = icosphere_mesh(0.04f, 3);
  Eigen::Isometry3f left = Eigen::Isometry3f::Identity(), right = Eigen::Isometry3f::Identity();
  left.translation() << -0.03f, 0, 0;
  right.translation() << 0.03f, 0, 0;
  const TsdfVolume volume =
      TsdfVolume::from_meshes(grid_around(0.1f, voxel, truncation), {sphere, sphere}, {left, right});
  // The overlap in the middle is inside both.
  EXPECT_LT(volume.value_at({0, 0, 0}), -0.009f);
  EXPECT_NEAR(volume.value_at({-0.03f, 0, 0}), -truncation, 1e-6);
  EXPECT_NEAR(volume.value_at({0.075f, 0, 0}), 0.005f, 1e-3);
  EXPECT_NEAR(volume.value_at({0, 0.05f, 0}), std::hypot(0.03f, 0.05f) - 0.04f, 1e-3);
}

// A scene assembled from an asset's own volume, resampled at its pose, against
// the scene built from the mesh directly and against the exact distance.
TEST(TsdfFromMeshes, AssetVolumePlacedInASceneMatchesTheMesh) {
  const float voxel = 0.005f, truncation = 0.02f, radius = 0.05f;
  const Mesh sphere = icosphere_mesh(radius, 4);
  const TsdfVolume asset =
      TsdfVolume::from_meshes(TsdfGrid::covering(sphere.bounds(), voxel, truncation, truncation + voxel),
                              {sphere}, {Eigen::Isometry3f::Identity()});
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() = Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() << 0.0123f, -0.0211f, 0.0037f;
  const TsdfGrid grid = grid_around(0.1f, voxel, truncation);
  const TsdfVolume direct = TsdfVolume::from_meshes(grid, {sphere}, {pose});
  TsdfVolume placed(grid);
  placed.add_volume(asset, pose);
  double worst = 0;
  for (int k = 0; k < grid.dims.z(); ++k) {
    for (int j = 0; j < grid.dims.y(); ++j) {
      for (int i = 0; i < grid.dims.x(); ++i) {
        const std::size_t n = placed.index(i, j, k);
        const double exact =
            clamp_band((placed.position(i, j, k) - pose.translation()).norm() - radius, truncation);
        worst = std::max(worst, std::abs(placed.values()[n] - exact));
        ASSERT_NEAR(placed.values()[n], direct.values()[n], voxel / 2)
            << "sample " << i << " " << j << " " << k;
      }
    }
  }
  EXPECT_LT(worst, voxel / 2);
  EXPECT_GT(placed.observed_count(), 0u);
}

TEST(TsdfFromMeshes, RejectsBadInput) {
  const TsdfGrid grid = grid_around(0.1f, 0.01f, 0.03f);
  const Mesh box = box_mesh({0.02f, 0.02f, 0.02f});
  EXPECT_THROW((void)TsdfVolume::from_meshes(grid, {Mesh{}}, {Eigen::Isometry3f::Identity()}), InputError);
  EXPECT_THROW((void)TsdfVolume::from_meshes(grid, {box, box}, {Eigen::Isometry3f::Identity()}), InputError);
  Mesh broken = box;
  broken.faces(1, 3) = 42;
  EXPECT_THROW((void)TsdfVolume::from_meshes(grid, {broken}, {Eigen::Isometry3f::Identity()}), InputError);
  Mesh nan = box;
  nan.vertices(0, 0) = std::nanf("");
  EXPECT_THROW((void)TsdfVolume::from_meshes(grid, {nan}, {Eigen::Isometry3f::Identity()}), InputError);
  TsdfGrid zero = grid;
  zero.voxel_size = 0;
  EXPECT_THROW((void)TsdfVolume::from_meshes(zero, {box}, {Eigen::Isometry3f::Identity()}), InputError);
}

TEST(TsdfFromMeshes, OpenMeshIsRejectedOrAnUnsignedShell) {
  const TsdfGrid grid = grid_around(0.1f, 0.005f, 0.02f);
  Mesh open = box_mesh({0.04f, 0.04f, 0.04f});
  open.faces.conservativeResize(3, 10);  // no +x face
  EXPECT_THROW((void)TsdfVolume::from_meshes(grid, {open}, {Eigen::Isometry3f::Identity()}), InputError);
  FromMeshesOptions options;
  options.allow_open_meshes = true;
  const TsdfVolume volume = TsdfVolume::from_meshes(grid, {open}, {Eigen::Isometry3f::Identity()}, options);
  EXPECT_NEAR(volume.value_at({0.0f, 0.0f, 0.03f}), 0.01f, 1e-5);  // 1 cm under the top face, unsigned
  EXPECT_NEAR(volume.value_at({0.0f, 0.0f, 0.0f}), 0.02f, 1e-5);   // beyond the band, not "inside"
}

TEST(TsdfFromMeshes, SplitSeamVerticesAreWelded) {
  // Every face with its own three vertices, as files with texture seams store them.
  const Mesh box = box_mesh({0.03f, 0.03f, 0.03f});
  Mesh soup;
  soup.vertices.resize(3, box.faces.cols() * 3);
  soup.faces.resize(3, box.faces.cols());
  for (Eigen::Index f = 0; f < box.faces.cols(); ++f) {
    for (int c = 0; c < 3; ++c) {
      soup.vertices.col(3 * f + c) = box.vertices.col(box.faces(c, f));
      soup.faces(c, f) = static_cast<int>(3 * f + c);
    }
  }
  const TsdfVolume volume =
      TsdfVolume::from_meshes(grid_around(0.08f, 0.005f, 0.02f), {soup}, {Eigen::Isometry3f::Identity()});
  EXPECT_NEAR(volume.value_at({0, 0, 0}), -0.02f, 1e-6);
}

// The gradient is that of the trilinear interpolant, so finite differences of
// query() itself must agree away from cell faces (where it is discontinuous).
TEST(TsdfQuery, GradientMatchesFiniteDifferences) {
  const float voxel = 0.005f, truncation = 0.02f;
  const TsdfVolume volume = TsdfVolume::from_meshes(
      grid_around(0.1f, voxel, truncation), {icosphere_mesh(0.05f, 3)}, {Eigen::Isometry3f::Identity()});
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cell(2, volume.grid().dims.x() - 3);
  std::uniform_real_distribution<float> frac(0.1f, 0.9f);
  Eigen::Matrix3Xf points(3, 500);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    for (int a = 0; a < 3; ++a) {
      points(a, i) = volume.grid().origin[a] + (static_cast<float>(cell(rng)) + frac(rng)) * voxel;
    }
  }
  Eigen::VectorXf values;
  Eigen::Matrix3Xf gradients;
  volume.query(points, values, &gradients);
  const float h = 1e-4f * voxel * 100;  // 0.05 voxel: stays inside the cell
  int checked = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3f plus = points.col(i), minus = points.col(i);
      plus[a] += h;
      minus[a] -= h;
      const double fd = (static_cast<double>(volume.value_at(plus)) - volume.value_at(minus)) / (2.0 * h);
      EXPECT_NEAR(gradients(a, i), fd, 2e-3) << "point " << i << " axis " << a;
    }
    // Inside the band and away from the clamp, the field is a distance: |grad| ~ 1, along the radius.
    if (std::abs(values[i]) < 0.01f && points.col(i).norm() > 0.02f) {
      EXPECT_GT(gradients.col(i).normalized().dot(points.col(i).normalized()), 0.97f);
      EXPECT_NEAR(gradients.col(i).norm(), 1.0f, 0.1f);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(TsdfQuery, OutsideTheVolumeIsFreeWithZeroGradient) {
  TsdfGrid grid;
  grid.voxel_size = 0.005f;
  grid.truncation = 0.02f;
  grid.origin = Eigen::Vector3f::Constant(-0.05f);
  grid.dims = {21, 21, 21};  // samples up to 0.05
  const TsdfVolume volume =
      TsdfVolume::from_meshes(grid, {box_mesh({0.1f, 0.1f, 0.1f})}, {Eigen::Isometry3f::Identity()});
  Eigen::Matrix3Xf points(3, 4);
  points << 0.0f, 0.051f, 0.0f, std::nanf(""),  //
      0.0f, 0.0f, -0.2f, 0.0f,                  //
      0.0f, 0.0f, 0.0f, 0.0f;
  Eigen::VectorXf values;
  Eigen::Matrix3Xf gradients;
  volume.query(points, values, &gradients);
  EXPECT_FLOAT_EQ(values[0], -0.02f);  // the whole volume is inside the box
  for (int i = 1; i < 4; ++i) {
    EXPECT_FLOAT_EQ(values[i], 0.02f) << i;
    EXPECT_EQ(gradients.col(i), Eigen::Vector3f::Zero()) << i;
  }
  // The last sample of each axis is still inside.
  EXPECT_FLOAT_EQ(volume.value_at(Eigen::Vector3f::Constant(0.0499999f)), -0.02f);
}

}  // namespace
}  // namespace gopla::geometry
