// Ray-cast rendering against closed forms: the depth of planes and a sphere,
// instance ids and colours where the objects are.
#include <gtest/gtest.h>

#include <cmath>

#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/render.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

CameraIntrinsics kinect() {
  CameraIntrinsics c;
  c.fx = c.fy = 525.0;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

// A square of side `side` in the z = 0 plane of its own frame (two triangles, facing +z).
Mesh square(float side) {
  Mesh m;
  const float h = 0.5f * side;
  m.vertices.resize(3, 4);
  m.vertices << -h, h, h, -h,  //
      -h, -h, h, h,            //
      0, 0, 0, 0;
  m.faces.resize(3, 2);
  m.faces << 0, 0,  //
      1, 2,         //
      2, 3;
  return m;
}

Eigen::Vector3d ray(const CameraIntrinsics& c, int u, int v) {
  return {(u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0};
}

TEST(Render, FrontoParallelPlane) {
  Renderer renderer;
  Mesh plane = square(10.0f);
  plane.rgb = Rgb(200, 100, 50);
  const int asset = renderer.add_asset(plane);
  renderer.add_instance(asset, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.5)), 7, "table");
  RenderOptions options;
  const Frame frame = renderer.render(kinect(), Eigen::Isometry3d::Identity(), options);
  ASSERT_EQ(frame.depth.width, 640);
  ASSERT_EQ(frame.rgb.channels, 3);
  for (const std::uint16_t d : frame.depth.data) ASSERT_EQ(d, 1500);
  for (const std::uint16_t id : frame.instances.data) ASSERT_EQ(id, 7);
  EXPECT_EQ(frame.classes.at(7), "table");
  ASSERT_TRUE(frame.T_world_camera.has_value());
  // Lambert with the light at the camera: colour (ambient + diffuse cos).
  for (const auto& [u, v] :
       {std::pair{320, 240}, std::pair{0, 0}, std::pair{639, 479}, std::pair{100, 400}}) {
    const double cosine = 1.0 / ray(kinect(), u, v).norm();
    const double shade = options.ambient + options.diffuse * cosine;
    EXPECT_NEAR(frame.rgb.at(u, v, 0), 200 * shade, 1.0) << u << "," << v;
    EXPECT_NEAR(frame.rgb.at(u, v, 1), 100 * shade, 1.0);
    EXPECT_NEAR(frame.rgb.at(u, v, 2), 50 * shade, 1.0);
  }
}

TEST(Render, TiltedPlaneFromAMovedCamera) {
  // A table plane z = 0 in the world, seen by a camera 0.8 m above it looking
  // down at 50 degrees; depth z(u, v) = n.(p0 - o) / n.(R d).
  Renderer renderer;
  const int asset = renderer.add_asset(square(6.0f));
  renderer.add_instance(asset, Eigen::Isometry3d::Identity(), 1);
  const double tilt = 50.0 * M_PI / 180.0;
  Eigen::Matrix3d R;  // camera axes in the world: x right, y down, z forward
  R.col(0) = Eigen::Vector3d(1, 0, 0);
  R.col(2) = Eigen::Vector3d(0, std::cos(tilt), -std::sin(tilt));
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0.1, -0.3, 0.8);
  const CameraIntrinsics cam = kinect();
  const Frame frame = renderer.render(cam, T);
  const Eigen::Vector3d n(0, 0, 1);
  int hits = 0;
  for (int v = 0; v < cam.height; v += 3) {
    for (int u = 0; u < cam.width; u += 3) {
      const Eigen::Vector3d d = R * ray(cam, u, v);
      const double denom = n.dot(d);
      if (denom >= 0) {  // at or above the horizon
        ASSERT_EQ(frame.depth.at(u, v), 0);
        continue;
      }
      const double z = n.dot(Eigen::Vector3d::Zero() - T.translation()) / denom;
      const Eigen::Vector3d p = T.translation() + z * d;
      const double off = std::max(std::abs(p.x()), std::abs(p.y()));
      if (off > 3.01) {
        ASSERT_EQ(frame.depth.at(u, v), 0) << u << "," << v;
      }
      if (off > 2.99) continue;  // off the square or on its edge
      ++hits;
      ASSERT_NEAR(frame.depth.at(u, v) * 1e-3, z, 1.0e-3) << u << "," << v;
    }
  }
  EXPECT_GT(hits, 15000);
}

TEST(Render, SphereDepthMatchesTheClosedForm) {
  Renderer renderer;
  const float radius = 0.1f;
  const int asset = renderer.add_asset(make_sphere_mesh(radius, 128));
  const Eigen::Vector3d centre(0.05, -0.03, 0.8);
  renderer.add_instance(asset, Eigen::Isometry3d(Eigen::Translation3d(centre)), 3);
  const CameraIntrinsics cam = kinect();
  const Frame frame = renderer.render(cam, Eigen::Isometry3d::Identity());
  int inside = 0;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d d = ray(cam, u, v);
      // Distance of the ray (a line through the origin) from the centre.
      const double along = d.dot(centre) / d.squaredNorm();
      const double miss = (along * d - centre).norm();
      const std::uint16_t depth = frame.depth.at(u, v);
      if (miss > 1.01 * radius) {
        ASSERT_EQ(depth, 0) << u << "," << v;
        ASSERT_EQ(frame.instances.at(u, v), 0);
        continue;
      }
      if (miss > 0.99 * radius) continue;  // the tessellated rim
      ASSERT_EQ(frame.instances.at(u, v), 3) << u << "," << v;
      if (miss > 0.9 * radius) continue;
      // |t d - c| = r: t = (d.c - sqrt((d.c)^2 - |d|^2 (|c|^2 - r^2))) / |d|^2, depth = t (d.z = 1).
      const double a = d.squaredNorm(), b = d.dot(centre);
      const double t = (b - std::sqrt(b * b - a * (centre.squaredNorm() - radius * radius))) / a;
      ASSERT_NEAR(depth * 1e-3, t, 1.0e-3) << u << "," << v;
      ++inside;
    }
  }
  EXPECT_GT(inside, 10000);
}

TEST(Render, InstancesAndColoursLandWhereExpected) {
  Renderer renderer;
  const int cube = renderer.add_asset(make_box_mesh(Eigen::Vector3f(0.1f, 0.1f, 0.1f)));
  // Two instances of one asset, one red and one blue, left and right of the axis.
  renderer.add_instance(cube, Eigen::Isometry3d(Eigen::Translation3d(-0.15, 0, 1.0)), 3, "left box",
                        Rgb(255, 0, 0));
  renderer.add_instance(cube, Eigen::Isometry3d(Eigen::Translation3d(0.15, 0.05, 1.0)), 9, "right box",
                        Rgb(0, 0, 255));
  RenderOptions options;
  options.background = Rgb(10, 20, 30);
  const CameraIntrinsics cam = kinect();
  const Frame frame = renderer.render(cam, Eigen::Isometry3d::Identity(), options);
  auto pixel_of = [&](const Eigen::Vector3d& p) {
    return std::pair{static_cast<int>(std::lround(cam.fx * p.x() / p.z() + cam.cx)),
                     static_cast<int>(std::lround(cam.fy * p.y() / p.z() + cam.cy))};
  };
  const auto [lu, lv] = pixel_of({-0.15, 0, 0.95});
  const auto [ru, rv] = pixel_of({0.15, 0.05, 0.95});
  EXPECT_EQ(frame.instances.at(lu, lv), 3);
  EXPECT_EQ(frame.instances.at(ru, rv), 9);
  EXPECT_EQ(frame.depth.at(lu, lv), 950);  // the front face at z = 0.95
  EXPECT_EQ(frame.depth.at(ru, rv), 950);
  EXPECT_GT(frame.rgb.at(lu, lv, 0), 200);
  EXPECT_EQ(frame.rgb.at(lu, lv, 2), 0);
  EXPECT_GT(frame.rgb.at(ru, rv, 2), 200);
  EXPECT_EQ(frame.rgb.at(ru, rv, 0), 0);
  // Between them and above them: background.
  EXPECT_EQ(frame.instances.at(320, 240), 0);
  EXPECT_EQ(frame.depth.at(320, 240), 0);
  EXPECT_EQ(frame.rgb.at(320, 240, 0), 10);
  EXPECT_EQ(frame.rgb.at(320, 240, 2), 30);
  EXPECT_EQ(frame.classes.size(), 2u);
  EXPECT_EQ(frame.classes.at(9), "right box");
  // The silhouette's width: from the front face's left edge (x = -0.2, z = 0.95)
  // to the far edge of the side face seen towards the axis (x = -0.1, z = 1.05).
  int width = 0;
  for (int u = 0; u < cam.width; ++u) width += frame.instances.at(u, lv) == 3 ? 1 : 0;
  EXPECT_NEAR(width, 525 * (-0.1 / 1.05 + 0.2 / 0.95), 1.5);

  // Moving one instance moves its pixels; clearing leaves the background.
  renderer.set_pose(0, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.0)));
  const Frame moved = renderer.render(cam, Eigen::Isometry3d::Identity(), options);
  EXPECT_EQ(moved.instances.at(320, 240), 3);
  EXPECT_EQ(moved.instances.at(lu, lv), 0);
  renderer.clear_instances();
  EXPECT_EQ(renderer.instance_count(), 0);
  EXPECT_EQ(renderer.asset_count(), 1);
  const Frame empty = renderer.render(cam, Eigen::Isometry3d::Identity(), options);
  for (const std::uint16_t d : empty.depth.data) ASSERT_EQ(d, 0);
  renderer.clear_assets();
  EXPECT_EQ(renderer.asset_count(), 0);
  EXPECT_THROW((void)renderer.add_instance(0, Eigen::Isometry3d::Identity(), 1), InputError);
  // A fast-built asset renders the same depth.
  const int fast = renderer.add_asset(make_box_mesh(Eigen::Vector3f(0.1f, 0.1f, 0.1f)), BvhBuild::Fast);
  renderer.add_instance(fast, Eigen::Isometry3d(Eigen::Translation3d(-0.15, 0, 1.0)), 3);
  EXPECT_EQ(renderer.render(cam, Eigen::Isometry3d::Identity(), options).depth.at(lu, lv), 950);
}

TEST(Render, VertexColoursAndNearestSurfaceWin) {
  Renderer renderer;
  Mesh green = square(0.4f);
  green.vertex_rgb.resize(3, 4);
  green.vertex_rgb.colwise() = Rgb(0, 250, 0);
  const int a = renderer.add_asset(green);
  const int b = renderer.add_asset(square(4.0f));  // grey, behind
  renderer.add_instance(b, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 2.0)), 2);
  renderer.add_instance(a, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.0)), 1);
  RenderOptions options;
  options.ambient = 0;
  options.diffuse = 1;
  const Frame f = renderer.render(kinect(), Eigen::Isometry3d::Identity(), options);
  EXPECT_EQ(f.instances.at(320, 240), 1);
  EXPECT_EQ(f.depth.at(320, 240), 1000);
  EXPECT_NEAR(f.rgb.at(320, 240, 1), 250, 1);
  EXPECT_EQ(f.rgb.at(320, 240, 0), 0);
  EXPECT_EQ(f.instances.at(10, 10), 2);
  EXPECT_EQ(f.depth.at(10, 10), 2000);
}

TEST(Render, ThreadsGiveTheSameFrameAndOptionsSkipImages) {
  Renderer renderer;
  for (int i = 0; i < 4; ++i) {
    const std::string category = procedural_categories()[static_cast<std::size_t>(i * 7)];
    const int asset = renderer.add_asset(make_procedural_mesh(category, 1));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(-0.3 + 0.2 * i, 0.05, 1.0);
    T.linear() = Eigen::AngleAxisd(0.4 * i, Eigen::Vector3d::UnitY()).toRotationMatrix();
    renderer.add_instance(asset, T, static_cast<std::uint16_t>(i + 1));
  }
  RenderOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const Frame a = renderer.render(kinect(), Eigen::Isometry3d::Identity(), one);
  const Frame b = renderer.render(kinect(), Eigen::Isometry3d::Identity(), three);
  EXPECT_TRUE(a.depth.data == b.depth.data);
  EXPECT_TRUE(a.rgb.data == b.rgb.data);
  EXPECT_TRUE(a.instances.data == b.instances.data);
  long hits = 0;
  for (const std::uint16_t d : a.depth.data) hits += d > 0 ? 1 : 0;
  EXPECT_GT(hits, 1000);
  RenderOptions depth_only;
  depth_only.rgb = false;
  depth_only.instances = false;
  const Frame c = renderer.render(kinect(), Eigen::Isometry3d::Identity(), depth_only);
  EXPECT_TRUE(c.rgb.empty());
  EXPECT_TRUE(c.instances.empty());
  EXPECT_TRUE(c.depth.data == a.depth.data);
}

TEST(Render, MaxDepthAndBadInput) {
  Renderer renderer;
  const int asset = renderer.add_asset(square(10.0f));
  renderer.add_instance(asset, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 3.0)), 1);
  RenderOptions near;
  near.max_depth = 2.0;
  const Frame f = renderer.render(kinect(), Eigen::Isometry3d::Identity(), near);
  EXPECT_EQ(f.depth.at(320, 240), 0);
  EXPECT_EQ(f.instances.at(320, 240), 0);

  EXPECT_THROW((void)renderer.add_asset(Mesh{}), InputError);
  EXPECT_THROW((void)renderer.add_instance(5, Eigen::Isometry3d::Identity(), 1), InputError);
  EXPECT_THROW((void)renderer.add_instance(asset, Eigen::Isometry3d::Identity(), 0), InputError);
  EXPECT_THROW(renderer.set_pose(9, Eigen::Isometry3d::Identity()), InputError);
  EXPECT_THROW((void)renderer.render(CameraIntrinsics{}, Eigen::Isometry3d::Identity()), InputError);
  Mesh broken = square(1.0f);
  broken.faces(0, 0) = 17;
  EXPECT_THROW((void)renderer.add_asset(broken), InputError);
}

}  // namespace
}  // namespace gopla::geometry
