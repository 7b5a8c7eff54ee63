// Projective integration of analytically rendered depth images of planes.
#include <gtest/gtest.h>

#include <cmath>

#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

CameraIntrinsics kinect() {
  CameraIntrinsics cam;
  cam.fx = cam.fy = 525.0;
  cam.cx = 319.5;
  cam.cy = 239.5;
  cam.width = 640;
  cam.height = 480;
  return cam;
}

// Depth (mm) of the plane n . p = d (camera frame) through every pixel centre.
Frame plane_frame(const Eigen::Vector3d& n, double d) {
  Frame frame;
  frame.camera = kinect();
  frame.depth = DepthImage(640, 480);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray((u - frame.camera.cx) / frame.camera.fx,
                                (v - frame.camera.cy) / frame.camera.fy, 1);
      const double z = d / n.dot(ray);
      if (z > 0 && z < 5) frame.depth.at(u, v) = static_cast<std::uint16_t>(std::lround(z * 1000));
    }
  }
  return frame;
}

struct ZeroCrossings {
  int columns = 0;
  double worst = 0;  // largest |found - expected|, metres
};

// Along each z column of the volume, the interpolated zero crossing between two
// observed samples, against the plane height `expected(x, y)` in the volume frame.
template <typename Expected>
ZeroCrossings zero_crossings(const TsdfVolume& volume, Expected expected) {
  ZeroCrossings out;
  const TsdfGrid& g = volume.grid();
  for (int j = 0; j < g.dims.y(); ++j) {
    for (int i = 0; i < g.dims.x(); ++i) {
      for (int k = 0; k + 1 < g.dims.z(); ++k) {
        const std::size_t a = volume.index(i, j, k), b = volume.index(i, j, k + 1);
        if (volume.weights()[a] == 0 || volume.weights()[b] == 0) continue;
        const float va = volume.values()[a], vb = volume.values()[b];
        if ((va > 0) == (vb > 0)) continue;
        const Eigen::Vector3f p = volume.position(i, j, k);
        const double z = p.z() + g.voxel_size * va / (va - vb);
        out.worst = std::max(out.worst, std::abs(z - expected(p.x(), p.y())));
        ++out.columns;
      }
    }
  }
  return out;
}

TsdfGrid camera_box_grid() {
  TsdfGrid grid;
  grid.voxel_size = 0.01f;
  grid.truncation = 0.04f;
  grid.origin << -0.25f, -0.2f, 0.55f;
  grid.dims = {51, 41, 71};
  return grid;
}

TEST(TsdfIntegrate, FrontoParallelPlaneCrossesZeroAtThePlane) {
  TsdfVolume volume(camera_box_grid());
  volume.integrate(plane_frame(Eigen::Vector3d::UnitZ(), 0.8), Eigen::Isometry3d::Identity());
  const ZeroCrossings found = zero_crossings(volume, [](double, double) { return 0.8; });
  EXPECT_EQ(found.columns, 51 * 41);
  EXPECT_LT(found.worst, 0.01);
  EXPECT_LT(found.worst, 0.002);  // mm quantisation only
  // Free space in front, unknown far behind the surface.
  const std::size_t front = volume.index(25, 20, 10), behind = volume.index(25, 20, 40);
  EXPECT_FLOAT_EQ(volume.values()[front], 0.04f);
  EXPECT_EQ(volume.weights()[front], 1.0f);
  EXPECT_EQ(volume.weights()[behind], 0.0f);
  EXPECT_NEAR(volume.value_at({0, 0, 0.78f}), 0.02f, 1e-3);
  EXPECT_NEAR(volume.value_at({0, 0, 0.82f}), -0.02f, 1e-3);
}

TEST(TsdfIntegrate, OccludedDepthFillsTheShadowBehindSurfaces) {
  TsdfVolume volume(camera_box_grid());
  IntegrateOptions options;
  options.occluded_depth = 0.1f;
  volume.integrate(plane_frame(Eigen::Vector3d::UnitZ(), 0.8), Eigen::Isometry3d::Identity(), options);
  const std::size_t shadow = volume.index(25, 20, 31), beyond = volume.index(25, 20, 37);  // z = 0.86, 0.92
  EXPECT_FLOAT_EQ(volume.values()[shadow], -0.04f);
  EXPECT_EQ(volume.weights()[shadow], 1.0f);
  EXPECT_EQ(volume.weights()[beyond], 0.0f);
  // One zero crossing per column: at the plane, no false one at the back of the band.
  const ZeroCrossings found = zero_crossings(volume, [](double, double) { return 0.8; });
  EXPECT_EQ(found.columns, 51 * 41);
  EXPECT_LT(found.worst, 0.002);
}

TEST(TsdfIntegrate, TiltedPlaneInCameraFrame) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.6, 1.0).normalized();
  const double d = n.dot(Eigen::Vector3d(0, 0, 0.9));
  TsdfVolume volume(camera_box_grid());
  volume.integrate(plane_frame(n, d), Eigen::Isometry3d::Identity());
  const ZeroCrossings found =
      zero_crossings(volume, [&](double x, double y) { return (d - n.x() * x - n.y() * y) / n.z(); });
  EXPECT_GT(found.columns, 1000);
  EXPECT_LT(found.worst, 0.01);
}

// The volume in the plane's own frame (z up towards the camera): the zero
// crossing must sit at z = 0 in every column, whatever T_volume_camera is.
TEST(TsdfIntegrate, VolumeInTheSupportFrame) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, -0.7, 1.0).normalized();
  const Eigen::Vector3d on_plane(0.05, 0.02, 0.0);
  const Eigen::Vector3d p0 = on_plane + Eigen::Vector3d(0, 0, 0.9 - on_plane.z());
  const double d = n.dot(p0);
  Eigen::Matrix3d R;  // columns: the volume's axes in the camera frame
  R.col(2) = -n;      // towards the camera
  R.col(0) = (Eigen::Vector3d::UnitX() - R(0, 2) * R.col(2)).normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Isometry3d T_camera_volume = Eigen::Isometry3d::Identity();
  T_camera_volume.linear() = R;
  T_camera_volume.translation() = p0;
  TsdfGrid grid;
  grid.voxel_size = 0.008f;
  grid.truncation = 0.03f;
  grid.origin << -0.2f, -0.2f, -0.1f;
  grid.dims = {51, 51, 26};
  TsdfVolume volume(grid);
  volume.integrate(plane_frame(n, d), T_camera_volume.inverse());
  const ZeroCrossings found = zero_crossings(volume, [](double, double) { return 0.0; });
  EXPECT_GT(found.columns, 51 * 51 / 2);
  EXPECT_LT(found.worst, grid.voxel_size);
  EXPECT_GT(volume.value_at({0, 0, 0.02f}), 0.0f);
  EXPECT_LT(volume.value_at({0, 0, -0.02f}), 0.0f);
}

TEST(TsdfIntegrate, ExcludedInstancesAndMasksUpdateNothing) {
  Frame frame = plane_frame(Eigen::Vector3d::UnitZ(), 0.8);
  frame.instances = InstanceImage(640, 480);
  InstanceImage mask(640, 480);
  for (int v = 200; v < 280; ++v) {
    for (int u = 280; u < 360; ++u) frame.instances.at(u, v) = 7;  // the object being placed
    for (int u = 400; u < 440; ++u) mask.at(u, v) = 1;
  }
  // (0, 0, 0.79) projects to the centre pixel, (-0.2, 0, 0.79) to u = 187 (outside both).
  const auto weight_at = [](const TsdfVolume& volume, float x) {
    const TsdfGrid& g = volume.grid();
    const int i = static_cast<int>(std::lround((x - g.origin.x()) / g.voxel_size));
    const int k = static_cast<int>(std::lround((0.79f - g.origin.z()) / g.voxel_size));
    return volume.weights()[volume.index(i, 20, k)];
  };
  TsdfVolume all(camera_box_grid()), excluded(camera_box_grid());
  all.integrate(frame, Eigen::Isometry3d::Identity());
  IntegrateOptions options;
  options.exclude_instances = {7};
  excluded.integrate(frame, Eigen::Isometry3d::Identity(), options);
  EXPECT_EQ(weight_at(all, 0.0f), 1.0f);
  EXPECT_EQ(weight_at(excluded, 0.0f), 0.0f);
  EXPECT_EQ(weight_at(excluded, -0.2f), 1.0f);
  EXPECT_LT(excluded.observed_count(), all.observed_count());

  TsdfVolume masked(camera_box_grid());
  IntegrateOptions mask_options;
  mask_options.exclude_mask = &mask;
  masked.integrate(frame, Eigen::Isometry3d::Identity(), mask_options);
  EXPECT_EQ(weight_at(masked, 0.0f), 1.0f);
  EXPECT_LT(masked.observed_count(), all.observed_count());
}

TEST(TsdfIntegrate, RepeatedFramesAverageAndCapTheWeight) {
  const Frame frame = plane_frame(Eigen::Vector3d::UnitZ(), 0.8);
  TsdfVolume volume(camera_box_grid());
  IntegrateOptions options;
  options.max_weight = 3;
  options.threads = 1;
  for (int n = 0; n < 5; ++n) volume.integrate(frame, Eigen::Isometry3d::Identity(), options);
  const std::size_t near = volume.index(25, 20, 24);  // z = 0.79
  EXPECT_EQ(volume.weights()[near], 3.0f);
  EXPECT_NEAR(volume.values()[near], 0.01f, 1e-5);
}

TEST(TsdfIntegrate, RejectsBadFrames) {
  TsdfVolume volume(camera_box_grid());
  Frame frame = plane_frame(Eigen::Vector3d::UnitZ(), 0.8);
  Frame small = frame;
  small.depth = DepthImage(320, 240);
  EXPECT_THROW(volume.integrate(small, Eigen::Isometry3d::Identity()), InputError);
  Frame no_camera = frame;
  no_camera.camera.fx = 0;
  EXPECT_THROW(volume.integrate(no_camera, Eigen::Isometry3d::Identity()), InputError);
  IntegrateOptions options;
  options.exclude_instances = {3};  // but the frame has no instance image
  EXPECT_THROW(volume.integrate(frame, Eigen::Isometry3d::Identity(), options), InputError);
  InstanceImage wrong(10, 10);
  IntegrateOptions mask_options;
  mask_options.exclude_mask = &wrong;
  EXPECT_THROW(volume.integrate(frame, Eigen::Isometry3d::Identity(), mask_options), InputError);
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_THROW(volume.integrate(frame, nan), InputError);
  EXPECT_EQ(volume.observed_count(), 0u);
}

}  // namespace
}  // namespace gopla::geometry
