// Scenes: the scene directory (round trip and every bad input), organized PCD
// files, and the real mOSD frames in GOPLA_SHARED_DATA.
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"

namespace {

namespace fs = std::filesystem;
using gopla::Frame;
using gopla::Scene;
using gopla::geometry::read_scene;
using gopla::geometry::write_scene;

// A 64x48 camera 0.6 m above a table pitched like mOSD's, with two boxes.
Scene synthetic_scene() {
  Scene scene;
  Frame& frame = scene.frame;
  frame.camera = {60.0, 61.0, 31.5, 23.5, 64, 48};
  frame.camera.depth_scale = 0.0005;
  frame.depth = gopla::DepthImage(64, 48);
  frame.rgb = gopla::RgbImage(64, 48, 3);
  frame.instances = gopla::InstanceImage(64, 48);
  const Eigen::Vector3d n(0, -0.8, -0.6);
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      const Eigen::Vector3d ray = frame.camera.unproject(u, v, 1.0);
      double z = -0.6 / n.dot(ray);
      int id = 1;
      if (u >= 10 && u < 20 && v >= 20 && v < 30) z -= 0.05, id = 2;
      if (u >= 40 && u < 52 && v >= 15 && v < 25) z -= 0.08, id = 3;
      if (u == 0) z = 0, id = 0;  // an invalid column
      frame.depth.at(u, v) = static_cast<std::uint16_t>(std::lround(z / frame.camera.depth_scale));
      frame.instances.at(u, v) = static_cast<std::uint16_t>(id);
      for (int c = 0; c < 3; ++c) frame.rgb.at(u, v, c) = static_cast<std::uint8_t>(u * (c + 1) + v);
    }
  }
  frame.classes = {{1, "table"}, {2, "mug"}, {3, "book"}};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() << 0.1, -0.2, 1.3;
  frame.T_world_camera = T;
  scene.support_instance = 1;
  return scene;
}

class SceneIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gopla-scene-io-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    scene_dir_ = dir_ / "scene";
    write_scene(synthetic_scene(), scene_dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

  // read_scene(path) must throw InputError whose message holds every `parts`.
  static void expect_input_error(const fs::path& path, std::initializer_list<std::string> parts,
                                 const gopla::geometry::SceneReadOptions& options = {}) {
    try {
      (void)read_scene(path, options);
      ADD_FAILURE() << path << " was accepted";
    } catch (const gopla::InputError& e) {
      for (const auto& part : parts) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
            << "'" << part << "' not in: " << e.what();
      }
    }
  }

  fs::path dir_, scene_dir_;
};

TEST_F(SceneIo, DirectoryRoundTrip) {
  const Scene original = synthetic_scene();
  const Scene read = read_scene(scene_dir_);
  const Frame& a = original.frame;
  const Frame& b = read.frame;
  EXPECT_EQ(b.camera.fx, a.camera.fx);
  EXPECT_EQ(b.camera.cy, a.camera.cy);
  EXPECT_EQ(b.camera.width, 64);
  EXPECT_EQ(b.camera.depth_scale, 0.0005);
  EXPECT_EQ(b.depth.data, a.depth.data);
  EXPECT_EQ(b.rgb.data, a.rgb.data);
  EXPECT_EQ(b.instances.data, a.instances.data);
  EXPECT_EQ(b.classes, a.classes);
  ASSERT_TRUE(b.T_world_camera.has_value());
  EXPECT_TRUE(b.T_world_camera->isApprox(*a.T_world_camera, 1e-12));
  EXPECT_EQ(read.support_instance, 1);
  EXPECT_EQ(read.cloud.size(), 63 * 48) << "all but the invalid column";
  ASSERT_TRUE(read.cloud.has_instance());
  ASSERT_TRUE(read.support.valid());
  EXPECT_NEAR(read.support.offset, 0.6, 0.005);
  EXPECT_LT((read.support.normal - Eigen::Vector3d(0, -0.8, -0.6)).norm(), 0.02);
  // The boxes stand 5 and 8 cm proud of the table along the rays: footprints above it.
  const auto footprints = gopla::geometry::instance_footprints(read);
  ASSERT_EQ(footprints.size(), 2U);
  EXPECT_EQ(footprints[0].id, 2);
  EXPECT_EQ(footprints[0].points, 100);
  EXPECT_GT(footprints[1].footprint.max_z, 0.03);
}

TEST_F(SceneIo, DepthOnlySceneWithoutInstances) {
  Scene scene = synthetic_scene();
  scene.frame.rgb = {};
  scene.frame.instances = {};
  scene.frame.classes.clear();
  scene.frame.T_world_camera.reset();
  write_scene(scene, scene_dir_);  // over the full one: stale files go
  EXPECT_FALSE(fs::exists(scene_dir_ / "rgb.png"));
  EXPECT_FALSE(fs::exists(scene_dir_ / "objects.yaml"));
  const Scene read = read_scene(scene_dir_);
  EXPECT_TRUE(read.frame.rgb.empty());
  EXPECT_FALSE(read.cloud.has_instance());
  EXPECT_EQ(read.support_instance, 0);
  EXPECT_TRUE(read.support.valid()) << "fitted on the whole cloud";
}

TEST_F(SceneIo, MissingFiles) {
  expect_input_error(dir_ / "nowhere", {"nowhere", "no such scene"});
  fs::remove(scene_dir_ / "depth.png");
  expect_input_error(scene_dir_, {"depth.png", "no such file"});
  fs::remove(scene_dir_ / "camera.yaml");
  expect_input_error(scene_dir_, {"camera.yaml", "no such file"});
  write_text(dir_ / "notes.txt", "hello");
  expect_input_error(dir_ / "notes.txt", {"notes.txt", "not a scene"});
  gopla::geometry::SceneReadOptions options;
  options.objects_file = dir_ / "absent.yaml";
  write_scene(synthetic_scene(), scene_dir_);
  expect_input_error(scene_dir_, {"absent.yaml", "no such file"}, options);
}

TEST_F(SceneIo, WrongBitDepth) {
  cv::imwrite((scene_dir_ / "depth.png").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(100)));
  expect_input_error(scene_dir_, {"depth.png", "16-bit", "got 8-bit"});
  write_scene(synthetic_scene(), scene_dir_);
  cv::imwrite((scene_dir_ / "rgb.png").string(), cv::Mat(48, 64, CV_16UC3, cv::Scalar(100, 100, 100)));
  expect_input_error(scene_dir_, {"rgb.png", "8-bit", "got 16-bit"});
  write_scene(synthetic_scene(), scene_dir_);
  cv::imwrite((scene_dir_ / "depth.png").string(), cv::Mat(48, 64, CV_16UC3, cv::Scalar(100, 100, 100)));
  expect_input_error(scene_dir_, {"depth.png", "single-channel", "3 channels"});
  write_scene(synthetic_scene(), scene_dir_);
  write_text(scene_dir_ / "depth.png", "not a png");
  expect_input_error(scene_dir_, {"depth.png", "not a PNG file"});
  // A PNG signature and header followed by garbage: decoded, and refused.
  std::string broken("\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x00\x40\x00\x00\x00\x30", 24);
  write_text(scene_dir_ / "depth.png", broken + "garbage");
  expect_input_error(scene_dir_, {"depth.png", "cannot decode"});
}

TEST_F(SceneIo, SizeMismatches) {
  cv::imwrite((scene_dir_ / "rgb.png").string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(1, 2, 3)));
  expect_input_error(scene_dir_, {"rgb.png", "32x24", "camera.yaml is 64x48"});
  write_scene(synthetic_scene(), scene_dir_);
  cv::imwrite((scene_dir_ / "depth.png").string(), cv::Mat(48, 60, CV_16UC1, cv::Scalar(1000)));
  expect_input_error(scene_dir_, {"depth.png", "60x48", "camera.yaml is 64x48"});
  write_scene(synthetic_scene(), scene_dir_);
  cv::imwrite((scene_dir_ / "instances.png").string(), cv::Mat(40, 64, CV_16UC1, cv::Scalar(1)));
  expect_input_error(scene_dir_, {"instances.png", "64x40"});
}

TEST_F(SceneIo, AllInvalidDepth) {
  cv::imwrite((scene_dir_ / "depth.png").string(), cv::Mat(48, 64, CV_16UC1, cv::Scalar(0)));
  expect_input_error(scene_dir_, {"depth.png", "no valid depth"});
  // Valid values, but all beyond the usable range (10 m).
  cv::imwrite((scene_dir_ / "depth.png").string(), cv::Mat(48, 64, CV_16UC1, cv::Scalar(60000)));
  expect_input_error(scene_dir_, {"usable range"});
}

TEST_F(SceneIo, MalformedCameraYaml) {
  const fs::path camera = scene_dir_ / "camera.yaml";
  const std::string good = "fx: 60\nfy: 61\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n";
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {"fy: 61\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n", {"missing field 'fx'"}},
      {"fx: sixty\nfy: 61\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n",
       {"camera.yaml:1:", "'fx' must be a number"}},
      {good + "depth_scale: -1\n", {"camera.yaml:7:", "'depth_scale' must be positive"}},
      {"fx: 60\nfy: 61\ncx: 31.5\ncy: 23.5\nwidth: 64.5\nheight: 48\n", {"'width'", "whole number"}},
      {good + "T_world_camera: [1, 0, 0]\n", {"camera.yaml:7:", "'T_world_camera'", "16 numbers", "got 3"}},
      {good + "T_world_camera: [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]\n", {"'T_world_camera'", "not a rigid"}},
      {good + "fxx: 3\n", {"camera.yaml:7:", "unknown field 'fxx'"}},
      {"fx: [60\n", {"camera.yaml:", "not valid YAML"}},
      {"- 60\n- 61\n", {"camera.yaml", "expected a map"}},
      {"fx: 0\nfy: 61\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n", {"'fx' must be positive"}},
      // Issue 21, B6 and B8: absurd intrinsics are refused by name, not met later as a flat or infinite
      // cloud.
      {"fx: 1e12\nfy: 61\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n",
       {"camera.yaml:1:", "'fx' 1e+12 gives a field of view of", "expected 2 to 175"}},
      {"fx: 60\nfy: 1e-300\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n",
       {"camera.yaml:2:", "'fy' 1e-300 gives a field of view of 180 degrees"}},
      {"fx: 60\nfy: 61\ncx: 1e9\ncy: 23.5\nwidth: 64\nheight: 48\n",
       {"camera.yaml:3:", "'cx' 1e+09 is outside the image"}},
      {good + "depth_scale: 5\n", {"camera.yaml:7:", "'depth_scale' 5 is not metres per depth unit"}},
      // Issue 21, B7: a frame larger than any sensor's is refused before any image is decoded.
      {"fx: 20000\nfy: 20000\ncx: 9999.5\ncy: 9999.5\nwidth: 20000\nheight: 20000\n",
       {"camera.yaml:5:", "20000x20000 pixels: 400000000 is more than the 16777216",
        "GOPLA_MAX_IMAGE_PIXELS"}}};
  for (const auto& [text, parts] : cases) {
    SCOPED_TRACE(text);
    write_text(camera, text);
    for (const auto& part : parts) {
      try {
        (void)read_scene(scene_dir_);
        ADD_FAILURE() << "accepted";
      } catch (const gopla::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
            << "'" << part << "' not in: " << e.what();
      }
    }
  }
  write_text(
      camera,
      good + "T_world_camera:\n  - [1, 0, 0, 0.5]\n  - [0, 1, 0, 0]\n  - [0, 0, 1, 0]\n  - [0, 0, 0, 1]\n");
  const Scene read = read_scene(scene_dir_);
  ASSERT_TRUE(read.frame.T_world_camera.has_value()) << "4 rows of 4 are fine too";
  EXPECT_EQ(read.frame.T_world_camera->translation().x(), 0.5);
}

TEST_F(SceneIo, ObjectsYamlNamingAnAbsentInstance) {
  write_text(scene_dir_ / "objects.yaml", "1: table\n2: mug\n9: bottle\n");
  expect_input_error(scene_dir_, {"objects.yaml:3", "instance 9", "bottle", "instances.png"});
  write_text(scene_dir_ / "objects.yaml", "1: table\nsupport: 7\n");
  expect_input_error(scene_dir_, {"objects.yaml", "support instance 7"});
  write_text(scene_dir_ / "objects.yaml", "1: table\nmug: 2\n");
  expect_input_error(scene_dir_, {"objects.yaml", "names no scene 'scene'"});
  write_text(scene_dir_ / "objects.yaml", "1: table\n-3: mug\n");
  expect_input_error(scene_dir_, {"objects.yaml:2:", "'-3' is not an instance id"});
  write_text(scene_dir_ / "objects.yaml", "1: table\n2: [a, b]\n");
  expect_input_error(scene_dir_, {"objects.yaml:2:", "must be a non-empty name"});
  fs::remove(scene_dir_ / "instances.png");
  write_text(scene_dir_ / "objects.yaml", "2: mug\n");
  expect_input_error(scene_dir_, {"objects.yaml", "no instances.png"});
  // Keyed by scene name (the directory's), like the mOSD file.
  write_scene(synthetic_scene(), scene_dir_);
  write_text(scene_dir_ / "objects.yaml", "other: {2: cup}\nscene: {2: cup, 3: laptop, support: 1}\n");
  const Scene read = read_scene(scene_dir_);
  EXPECT_EQ(read.frame.classes, (std::map<int, std::string>{{2, "cup"}, {3, "laptop"}}));
  EXPECT_EQ(read.support_instance, 1);
  EXPECT_EQ(read_scene(scene_dir_.string() + "/").frame.classes.size(), 2U)
      << "a trailing slash keeps the name";
}

// ---- ROS conventions: camera_info YAML, float depth in metres ----

// The synthetic scene's camera as a ROS camera_info YAML (camera_calibration's layout).
std::string ros_camera_info(const std::string& distortion_model = "plumb_bob",
                            const std::string& coefficients = "[0, 0, 0, 0, 0]",
                            const std::string& rectification = "[1, 0, 0, 0, 1, 0, 0, 0, 1]",
                            const std::string& matrix = "[60, 0, 31.5, 0, 61, 23.5, 0, 0, 1]") {
  return "image_width: 64\nimage_height: 48\ncamera_name: head_camera\ncamera_matrix:\n  rows: 3\n  cols: 3\n"
         "  data: " +
         matrix + "\ndistortion_model: " + distortion_model +
         "\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: " + coefficients +
         "\nrectification_matrix:\n  rows: 3\n  cols: 3\n  data: " + rectification +
         "\nprojection_matrix:\n  rows: 3\n  cols: 4\n  data: [60, 0, 31.5, 0, 0, 61, 23.5, 0, 0, 0, 1, 0]\n"
         "depth_scale: 0.0005\n";
}

TEST_F(SceneIo, RosCameraInfoIsTheSameCamera) {
  const Scene ours = read_scene(scene_dir_);
  write_text(scene_dir_ / "camera.yaml", ros_camera_info());
  const Scene ros = read_scene(scene_dir_);
  EXPECT_EQ(ros.frame.camera.fx, 60);
  EXPECT_EQ(ros.frame.camera.fy, 61);
  EXPECT_EQ(ros.frame.camera.cx, 31.5);
  EXPECT_EQ(ros.frame.camera.cy, 23.5);
  EXPECT_EQ(ros.frame.camera.width, 64);
  EXPECT_EQ(ros.frame.depth.data, ours.frame.depth.data) << "zero distortion: the images as they are";
  EXPECT_EQ(ros.frame.instances.data, ours.frame.instances.data);
}

TEST_F(SceneIo, RosCameraInfoMistakesAreNamed) {
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {ros_camera_info("plumb_bob", "[0, 0, 0, 0, 0]", "[1, 0, 0, 0, 1, 0, 0, 0, 1]",
                       "[60, 2, 31.5, 0, 61, 23.5, 0, 0, 1]"),
       {"camera.yaml:7:", "a pinhole camera without skew"}},
      {ros_camera_info("plumb_bob", "[0, 0, 0, 0, 0]", "[0.9, 0, 0.1, 0, 1, 0, -0.1, 0, 0.9]"),
       {"camera.yaml:", "'rectification_matrix' is not the identity"}},
      {ros_camera_info("equidistant", "[0.1, 0.01, 0, 0]"),
       {"camera.yaml:8:", "distortion model 'equidistant' with 4 coefficients", "cv::fisheye"}},
      {ros_camera_info("plumb_bob", "[0, 0, 0, 0, 0]", "[1, 0, 0, 0, 1, 0, 0, 0, 1]",
                       "[1e12, 0, 31.5, 0, 61, 23.5, 0, 0, 1]"),
       {"camera.yaml:7:", "'camera_matrix[0] (fx)' 1e+12 gives a field of view"}},
      {ros_camera_info() + "frame: camera\n", {"unknown field 'frame'"}},
      {"image_width: 64\nimage_height: 48\n", {"missing field 'camera_matrix'"}}};
  for (const auto& [text, parts] : cases) {
    SCOPED_TRACE(text);
    write_text(scene_dir_ / "camera.yaml", text);
    try {
      (void)read_scene(scene_dir_);
      ADD_FAILURE() << "accepted";
    } catch (const gopla::InputError& e) {
      for (const auto& part : parts)
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
}

// A distorted camera's images are undistorted: a dot seen at a distorted
// pixel lands where cv::undistortPoints says the pinhole camera sees it.
TEST_F(SceneIo, RosDistortionIsUndone) {
  const double k1 = 0.5;
  const cv::Matx33d K(60, 0, 31.5, 0, 61, 23.5, 0, 0, 1);
  const std::vector<double> D{k1, 0, 0, 0, 0};
  cv::Mat depth(48, 64, CV_16UC1, cv::Scalar(0));
  depth(cv::Rect(56, 40, 3, 3)).setTo(2000);  // a dot near the corner, where distortion is large
  cv::imwrite((scene_dir_ / "depth.png").string(), depth);
  fs::remove(scene_dir_ / "rgb.png");
  fs::remove(scene_dir_ / "instances.png");
  fs::remove(scene_dir_ / "objects.yaml");
  write_text(scene_dir_ / "camera.yaml", ros_camera_info("plumb_bob", "[0.5, 0, 0, 0, 0]"));
  gopla::geometry::SceneReadOptions options;
  options.fit_support = false;
  const Scene scene = read_scene(scene_dir_, options);
  std::vector<cv::Point2d> seen{{57, 41}}, ideal;
  cv::undistortPoints(seen, ideal, K, D, cv::noArray(), K);
  double su = 0, sv = 0, n = 0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      if (scene.frame.depth.at(u, v) == 0) continue;
      EXPECT_EQ(scene.frame.depth.at(u, v), 2000) << "nearest neighbour, never blended";
      su += u, sv += v, n += 1;
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(su / n, ideal[0].x, 1.0);
  EXPECT_NEAR(sv / n, ideal[0].y, 1.0);
  EXPECT_GT(std::hypot(ideal[0].x - 57, ideal[0].y - 41), 2.0) << "the test moves the dot";
}

// Float depth in metres (ROS 32FC1) as a 32-bit TIFF or a .npy, beside the uint16 PNG.
TEST_F(SceneIo, FloatDepthInMetresAsTiffOrNpy) {
  const Scene png = read_scene(scene_dir_);
  const gopla::Frame& f = png.frame;
  cv::Mat metres(48, 64, CV_32FC1);
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      const std::uint16_t d = f.depth.at(u, v);
      metres.at<float>(v, u) =
          d == 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(d * f.camera.depth_scale);
    }
  }
  fs::remove(scene_dir_ / "depth.png");
  ASSERT_TRUE(cv::imwrite((scene_dir_ / "depth.tiff").string(), metres));
  EXPECT_EQ(read_scene(scene_dir_).frame.depth.data, f.depth.data) << "depth.tiff";
  // numpy.save's layout: magic, version 1.0, a padded header dict, the data.
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (48, 64), }";
  header.append(64 - (10 + header.size() + 1) % 64, ' ');
  header += '\n';
  std::string npy = std::string("\x93NUMPY\x01\x00", 8);
  npy += static_cast<char>(header.size() & 0xff);
  npy += static_cast<char>(header.size() >> 8);
  npy += header;
  npy.append(reinterpret_cast<const char*>(metres.data), metres.total() * sizeof(float));
  std::ofstream(scene_dir_ / "depth.npy", std::ios::binary) << npy;
  expect_input_error(scene_dir_, {"depth.tiff and depth.npy: two depth images; keep one"});
  fs::remove(scene_dir_ / "depth.tiff");
  EXPECT_EQ(read_scene(scene_dir_).frame.depth.data, f.depth.data) << "depth.npy";
  auto with_header = [&](const std::string& from, const std::string& to) {
    std::string changed = npy;
    changed.replace(changed.find(from), from.size(), to);
    std::ofstream(scene_dir_ / "depth.npy", std::ios::binary) << changed;
  };
  with_header("'<f4'", "'<i4'");
  expect_input_error(scene_dir_,
                     {"depth.npy: depth as .npy must be float32 (or float64) metres, got dtype '<i4'"});
  with_header("False", "True ");
  expect_input_error(scene_dir_, {"depth.npy: a Fortran-ordered .npy"});
  with_header("(48, 64)", "(64, 48)");
  expect_input_error(scene_dir_, {"depth.npy: the image is 48x64, camera.yaml is 64x48"});
  std::ofstream(scene_dir_ / "depth.npy", std::ios::binary) << npy.substr(0, npy.size() - 10);
  expect_input_error(scene_dir_, {"depth.npy: truncated .npy data"});
  fs::remove(scene_dir_ / "depth.npy");
  expect_input_error(scene_dir_, {"depth.png: no such file (nor depth.tiff, depth.npy)"});
}

// An organized ASCII PCD of `width` x `height` points, `point(u, v)` giving
// "x y z rgb label" (rgb as a packed-uint32 number).
void write_pcd(const fs::path& file, int width, int height, const std::function<std::string(int, int)>& point,
               const std::string& viewpoint = "0 0 0 1 0 0 0") {
  std::ofstream out(file);
  out << "VERSION 0.7\nFIELDS x y z rgb label\nSIZE 4 4 4 4 4\nTYPE F F F U U\nCOUNT 1 1 1 1 1\nWIDTH "
      << width << "\nHEIGHT " << height << "\nVIEWPOINT " << viewpoint << "\nPOINTS " << width * height
      << "\nDATA ascii\n";
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) out << point(u, v) << "\n";
  }
}

TEST_F(SceneIo, OrganizedPcdWithMosdLabelsAndFittedIntrinsics) {
  // A 40x30 view of a tilted plane through a camera of fx 50, fy 52, cx 19.2, cy 14.7.
  const gopla::CameraIntrinsics cam{50, 52, 19.2, 14.7, 40, 30};
  const Eigen::Vector3d n(0, -0.8, -0.6);
  write_pcd(dir_ / "frame7.pcd", 40, 30, [&](int u, int v) {
    if (u < 3) return std::string("nan nan nan 0 0");
    const Eigen::Vector3d ray = cam.unproject(u, v, 1.0);
    const Eigen::Vector3d p = ray * (-0.7 / n.dot(ray));
    const int label = (u > 20 && u < 30 && v > 10 && v < 20) ? 23 : (u % 2 == 0 ? 1 : 4);  // 1-9: table parts
    const std::uint32_t rgb =
        (static_cast<std::uint32_t>(u) << 16) | (static_cast<std::uint32_t>(v) << 8) | 7;
    return std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + " " +
           std::to_string(rgb) + " " + std::to_string(label);
  });
  write_text(dir_ / "objects.yaml", "frame6: {5: cup}\nframe7: {2: mug}\n");
  const Scene scene = read_scene(dir_ / "frame7.pcd");
  EXPECT_NEAR(scene.frame.camera.fx, 50, 0.05);
  EXPECT_NEAR(scene.frame.camera.fy, 52, 0.05);
  EXPECT_NEAR(scene.frame.camera.cx, 19.2, 0.05);
  EXPECT_NEAR(scene.frame.camera.cy, 14.7, 0.05);
  EXPECT_EQ(scene.frame.depth.at(0, 5), 0) << "NaN = invalid";
  EXPECT_EQ(scene.frame.instances.at(25, 15), 2) << "label 23 -> instance 2";
  EXPECT_EQ(scene.frame.instances.at(5, 5), 1) << "labels 1-9 -> the support, instance 1";
  EXPECT_EQ(scene.frame.instances.at(6, 5), 1);
  EXPECT_EQ(scene.frame.rgb.at(25, 15, 0), 25);
  EXPECT_EQ(scene.frame.rgb.at(25, 15, 1), 15);
  EXPECT_EQ(scene.support_instance, 1);
  EXPECT_EQ(scene.frame.classes.at(2), "mug");
  EXPECT_EQ(scene.frame.classes.at(1), "table");
  EXPECT_EQ(scene.cloud.size(), 37 * 30);
  EXPECT_NEAR(scene.support.offset, 0.7, 0.003);
  // An explicit flat objects file instead.
  write_text(dir_ / "names.yaml", "2: cup\n");
  gopla::geometry::SceneReadOptions options;
  options.objects_file = dir_ / "names.yaml";
  EXPECT_EQ(read_scene(dir_ / "frame7.pcd", options).frame.classes.at(2), "cup");
  // The labels as plain instance ids.
  options.objects_file.clear();
  options.mosd_labels = false;
  write_text(dir_ / "objects.yaml", "frame7: {23: mug}\n");
  const Scene plain = read_scene(dir_ / "frame7.pcd", options);
  EXPECT_EQ(plain.frame.instances.at(25, 15), 23);
  EXPECT_EQ(plain.support_instance, 0);
}

TEST_F(SceneIo, PcdViewpointBecomesTheCameraPose) {
  // Points stored in a world frame; the header's VIEWPOINT is the camera's pose in it.
  const gopla::CameraIntrinsics cam{50, 50, 19.5, 14.5, 40, 30};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d T_world_camera = Eigen::Translation3d(0.1, -0.2, 0.5) * q;
  write_pcd(
      dir_ / "posed.pcd", 40, 30,
      [&](int u, int v) {
        const Eigen::Vector3d p = T_world_camera * cam.unproject(u, v, 1.0 + 0.01 * (u % 3));
        return std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + " 0 0";
      },
      "0.1 -0.2 0.5 " + std::to_string(q.w()) + " " + std::to_string(q.x()) + " " + std::to_string(q.y()) +
          " " + std::to_string(q.z()));
  gopla::geometry::SceneReadOptions options;
  options.fit_support = false;
  const Scene scene = read_scene(dir_ / "posed.pcd", options);
  ASSERT_TRUE(scene.frame.T_world_camera.has_value());
  EXPECT_TRUE(scene.frame.T_world_camera->isApprox(T_world_camera, 1e-5));
  EXPECT_NEAR(scene.frame.camera.fx, 50, 0.1) << "fitted in the camera frame";
  EXPECT_EQ(scene.frame.depth.at(7, 3), 1010);
}

TEST_F(SceneIo, BadPcdScenes) {
  write_pcd(dir_ / "nan.pcd", 8, 6, [](int, int) { return std::string("nan nan nan 0 0"); });
  expect_input_error(dir_ / "nan.pcd", {"nan.pcd", "no valid point"});
  write_pcd(dir_ / "flat.pcd", 48, 1, [](int u, int) { return std::to_string(u * 0.01) + " 0 1 0 0"; });
  expect_input_error(dir_ / "flat.pcd", {"flat.pcd", "not organized"});
  // A label no int holds was cast regardless (undefined; found by fuzz_pcd).
  write_pcd(dir_ / "label.pcd", 8, 6, [](int u, int v) {
    return std::to_string(0.01 * (u - 4)) + " " + std::to_string(0.01 * (v - 3)) + " 1 0 " +
           (u == 2 && v == 1 ? "3000000000" : "20");
  });
  expect_input_error(dir_ / "label.pcd",
                     {"label.pcd: label 3000000000", "is not a whole number an int holds"});
  write_text(dir_ / "junk.pcd", "not a pcd\n");
  expect_input_error(dir_ / "junk.pcd", {"junk.pcd"});
  expect_input_error(dir_ / "gone.pcd", {"gone.pcd", "no such"});
  // objects.yaml beside it naming a label the frame does not have.
  write_pcd(dir_ / "few.pcd", 8, 6, [](int u, int v) {
    return std::to_string(0.01 * (u - 4)) + " " + std::to_string(0.01 * (v - 3)) + " 1 0 " +
           (u < 4 ? "1" : "20");
  });
  write_text(dir_ / "objects.yaml", "few: {2: box, 3: can}\n");
  gopla::geometry::SceneReadOptions options;
  options.fit_support = false;
  expect_input_error(dir_ / "few.pcd", {"objects.yaml", "instance 3", "can", "few.pcd"}, options);
  // An explicit objects file that names neither this scene nor ids.
  write_text(dir_ / "other.yaml", "frame1: {2: box}\n");
  options.objects_file = dir_ / "other.yaml";
  expect_input_error(dir_ / "few.pcd", {"other.yaml", "names no scene 'few'"}, options);
}

// The header is checked before PCL reads: PCL allocated what a header
// declared (2 GB for a 1 KB file) and printed a line per point of a field
// with an unknown TYPE.
TEST_F(SceneIo, PcdHeadersAreCheckedBeforeReading) {
  auto header = [](const std::string& type, const std::string& size, std::uint64_t width,
                   std::uint64_t height, const std::string& data) {
    return "VERSION 0.7\nFIELDS x y z\nSIZE " + size + "\nTYPE " + type + "\nCOUNT 1 1 1\nWIDTH " +
           std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
           "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " + data + "\n";
  };
  write_text(dir_ / "type.pcd", header("F Q F", "4 4 4", 8, 6, "ascii") + std::string(48 * 6, '0'));
  ::testing::internal::CaptureStderr();
  expect_input_error(dir_ / "type.pcd", {"type.pcd:4: field 'y' has TYPE 'Q'"});
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "nothing printed per point";
  write_text(dir_ / "size.pcd", header("F F F", "4 3 4", 8, 6, "ascii") + std::string(48 * 6, '0'));
  expect_input_error(dir_ / "size.pcd", {"size.pcd:4: field 'y' has TYPE 'F' with SIZE 3"});
  write_text(dir_ / "huge.pcd", header("F F F", "4 4 4", 100000000, 1, "binary") + std::string(1200, '\0'));
  expect_input_error(
      dir_ / "huge.pcd",
      {"huge.pcd:6: WIDTH x HEIGHT: 100000000 is more than the 16777216 points", "GOPLA_MAX_CLOUD_POINTS"});
  write_text(dir_ / "short.pcd", header("F F F", "4 4 4", 640, 480, "binary") + std::string(1200, '\0'));
  expect_input_error(dir_ / "short.pcd", {"short.pcd:10: the header declares 307200 points of 12 bytes",
                                          "holds only 1200 bytes"});
  std::string compressed = header("F F F", "4 4 4", 640, 480, "binary_compressed");
  const std::uint32_t sizes[2] = {100000, 640 * 480 * 12};
  compressed.append(reinterpret_cast<const char*>(sizes), sizeof sizes);
  write_text(dir_ / "packed.pcd", compressed + std::string(50, 'x'));
  expect_input_error(dir_ / "packed.pcd", {"packed.pcd:10: the compressed data claims 100000 bytes"});
  std::string fields = header("F F F", "4 4 4", 8, 6, "ascii");
  fields.replace(fields.find("SIZE 4 4 4"), 10, "SIZE 4 4");
  write_text(dir_ / "fields.pcd", fields);
  expect_input_error(dir_ / "fields.pcd", {"fields.pcd:3: SIZE has 2 entries for 3 FIELDS"});
  std::string points = header("F F F", "4 4 4", 8, 6, "ascii");
  points.replace(points.find("POINTS 48"), 9, "POINTS 47");
  write_text(dir_ / "points.pcd", points + std::string(300, '0'));
  expect_input_error(dir_ / "points.pcd", {"points.pcd:9: POINTS must be WIDTH x HEIGHT = 48"});
  // What PCL 1.13 mishandles (found by fuzz_pcd, confirmed with valgrind):
  // header lines after DATA, a VIEWPOINT that is not numbers, ASCII lines
  // that are not the declared numbers.
  write_text(dir_ / "after.pcd",
             header("F F F", "4 4 4", 8, 6, "binary") + "COLUMNS x y\n" + std::string(48 * 12, '\0'));
  expect_input_error(dir_ / "after.pcd", {"after.pcd:10: the data after DATA starts with 'COLUMNS'"});
  std::string viewpoint = header("F F F", "4 4 4", 8, 6, "ascii");
  viewpoint.replace(viewpoint.find("VIEWPOINT 0"), 11, "VIEWPOINT a0");
  write_text(dir_ / "viewpoint.pcd", viewpoint + std::string(300, '0'));
  expect_input_error(dir_ / "viewpoint.pcd", {"viewpoint.pcd:8: VIEWPOINT must be 7 numbers"});
  std::string lines;
  for (int i = 0; i < 48; ++i) lines += i == 20 ? "1 2 3 4 5\n" : "0.1 0.2 1\n";
  write_text(dir_ / "lines.pcd", header("F F F", "4 4 4", 8, 6, "ascii") + lines);
  expect_input_error(dir_ / "lines.pcd", {"lines.pcd:31: point 21 has 5 values, the header declares 3"});
  lines.replace(lines.find("1 2 3 4 5"), 9, "1 x 3");
  write_text(dir_ / "words.pcd", header("F F F", "4 4 4", 8, 6, "ascii") + lines);
  expect_input_error(dir_ / "words.pcd", {"words.pcd:31: '1 x 3' is not a line of numbers"});
  write_text(dir_ / "few.pcd",
             header("F F F", "4 4 4", 8, 6, "ascii") + lines.substr(0, 200) + "\n\n" + std::string(100, ' '));
  expect_input_error(dir_ / "few.pcd", {"few.pcd: 20 points of the header's 48 (truncated?)"});
  write_text(dir_ / "data.pcd", header("F F F", "4 4 4", 8, 6, "zip"));
  expect_input_error(dir_ / "data.pcd", {"data.pcd:10: DATA must be ascii, binary or binary_compressed"});
}

// A PNG's declared size is read before it is decoded: a small file may
// declare 20000x20000 pixels.
TEST_F(SceneIo, PngSizesAreCheckedBeforeDecoding) {
  // The scene's own depth.png, its IHDR saying 20000x20000 (bytes 16-23, big-endian).
  std::string png;
  {
    std::ifstream in(scene_dir_ / "depth.png", std::ios::binary);
    png.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(png.size(), 24U);
  for (const std::size_t at : {16, 20}) png.replace(at, 4, std::string("\x00\x00\x4e\x20", 4));
  { std::ofstream(scene_dir_ / "depth.png", std::ios::binary) << png; }
  expect_input_error(scene_dir_, {"depth.png: the image is 20000x20000, camera.yaml is 64x48"});
  write_scene(synthetic_scene(), scene_dir_);
  write_text(scene_dir_ / "rgb.png", "GIF89a not a png at all");
  expect_input_error(scene_dir_, {"rgb.png: not a PNG file"});
}

// ---- the real mOSD frames ----

fs::path mosd_dir() {
  return fs::path(GOPLA_SHARED_DATA) / "real" / "mosd";
}

TEST(MosdFrames, AllLoadWithTableBelowTheCameraAndPlausibleObjects) {
  if (!fs::exists(mosd_dir() / "objects.yaml")) {
    GTEST_SKIP() << "shared data absent: " << mosd_dir() << " (set GOPLA_SHARED_DATA)";
  }
  int frames = 0;
  for (const auto& entry : fs::directory_iterator(mosd_dir())) {
    if (entry.path().extension() != ".pcd") continue;
    ++frames;
    SCOPED_TRACE(entry.path().filename().string());
    const Scene scene = read_scene(entry.path());
    EXPECT_EQ(scene.frame.camera.width, 640);
    EXPECT_EQ(scene.frame.camera.height, 480);
    EXPECT_NEAR(scene.frame.camera.fx, 525.0, 0.5);
    EXPECT_NEAR(scene.frame.camera.cx, 319.5, 0.5);
    EXPECT_NEAR(scene.frame.camera.cy, 239.5, 0.5);
    EXPECT_GT(scene.cloud.size(), 100000);
    ASSERT_EQ(scene.support_instance, 1);
    ASSERT_TRUE(scene.support.valid());
    const double camera_height = gopla::geometry::height_above(scene.support, Eigen::Vector3d::Zero());
    EXPECT_GT(camera_height, 0.3) << "the camera is above the table";
    EXPECT_LT(camera_height, 2.0);
    EXPECT_GT(-scene.support.normal.y(), 0.5) << "the table's up is roughly image-up";
    // Every named object is an instance with a footprint of household size.
    const auto footprints = gopla::geometry::instance_footprints(scene);
    std::map<int, const gopla::geometry::Footprint*> by_id;
    for (const auto& f : footprints) by_id[f.id] = &f.footprint;
    for (const auto& [id, name] : scene.frame.classes) {
      if (id == scene.support_instance) continue;
      ASSERT_EQ(by_id.count(id), 1U) << "instance " << id << " (" << name << ") has no points";
      const auto extent = by_id[id]->extent();
      EXPECT_GE(extent.minCoeff(), 0.02) << id << " " << name;
      EXPECT_LE(extent.maxCoeff(), 0.60) << id << " " << name;
      EXPECT_LT(by_id[id]->max_z, 0.5) << id << " " << name;
      EXPECT_GT(by_id[id]->max_z, 0.02) << id << " " << name << " stands above the table";
    }
    EXPECT_GE(footprints.size(), 5U);
    EXPECT_EQ(footprints.size() + 1, scene.frame.classes.size()) << "every labelled instance is named";
  }
  EXPECT_EQ(frames, 19);
}

TEST(MosdFrames, ClassNamesKeyedByFrame) {
  const fs::path file = mosd_dir() / "objects.yaml";
  if (!fs::exists(file)) GTEST_SKIP() << "shared data absent: " << file << " (set GOPLA_SHARED_DATA)";
  const auto names = gopla::geometry::read_class_names(file, "test50");
  EXPECT_EQ(names.size(), 7U);
  EXPECT_EQ(names.at(2), "book");
  EXPECT_THROW((void)gopla::geometry::read_class_names(file, "test99"), gopla::InputError);
}

TEST(MosdFrames, Test50HasTheTableAndSevenObjects) {
  const fs::path file = mosd_dir() / "test50.pcd";
  if (!fs::exists(file)) GTEST_SKIP() << "shared data absent: " << file << " (set GOPLA_SHARED_DATA)";
  const Scene scene = read_scene(file);
  const auto footprints = gopla::geometry::instance_footprints(scene);
  ASSERT_EQ(footprints.size(), 7U);
  EXPECT_EQ(scene.frame.classes.at(2), "book");
  EXPECT_EQ(scene.frame.classes.at(8), "can");
  EXPECT_NEAR(scene.support.offset, 0.59, 0.02);
  // The book lies flat: thin, and wider than deep is tall.
  EXPECT_LT(footprints[0].footprint.max_z, 0.06);
  EXPECT_GT(footprints[0].footprint.area, 0.03);
}

}  // namespace
