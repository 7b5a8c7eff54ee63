// Point clouds with colour, instance ids and named fields through PCD and PLY.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "gopla/geometry/cloud_io.hpp"
#include "gopla/kernel/error.hpp"

namespace {

namespace fs = std::filesystem;
using gopla::PointCloud;
using gopla::geometry::CloudEncoding;
using gopla::geometry::read_point_cloud;
using gopla::geometry::write_point_cloud;

class CloudIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gopla-cloud-io-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

PointCloud sample_cloud() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-2, 2);
  PointCloud cloud;
  const Eigen::Index n = 1000;
  cloud.xyz.resize(3, n);
  cloud.rgb.resize(3, n);
  cloud.instance.resize(n);
  Eigen::VectorXf affordance(n), score(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    cloud.xyz.col(i) << u(rng), u(rng), u(rng) + 3;
    cloud.rgb.col(i) << static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(3 * i),
        static_cast<std::uint8_t>(255 - i % 256);
    cloud.instance(i) = static_cast<int>(i % 7);
    affordance(i) = static_cast<float>(i) / n;
    score(i) = u(rng) * 1e-3f;
  }
  cloud.set_field("affordance", affordance);
  cloud.set_field("score_2", score);
  return cloud;
}

void expect_same(const PointCloud& a, const PointCloud& b, float tolerance) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LE((a.xyz - b.xyz).cwiseAbs().maxCoeff(), tolerance);
  ASSERT_TRUE(b.has_rgb());
  EXPECT_EQ(a.rgb, b.rgb);
  ASSERT_TRUE(b.has_instance());
  EXPECT_EQ(a.instance, b.instance);
  ASSERT_EQ(b.fields.size(), a.fields.size());
  for (const auto& [name, values] : a.fields) {
    const Eigen::VectorXf* read = b.field(name);
    ASSERT_NE(read, nullptr) << name;
    EXPECT_LE((values - *read).cwiseAbs().maxCoeff(),
              tolerance * std::max(1.0f, values.cwiseAbs().maxCoeff()))
        << name;
  }
}

TEST_F(CloudIo, RoundTripsThroughEveryFormat) {
  const PointCloud cloud = sample_cloud();
  const std::pair<std::string, CloudEncoding> cases[] = {{"binary.pcd", CloudEncoding::Binary},
                                                         {"ascii.pcd", CloudEncoding::Ascii},
                                                         {"compressed.pcd", CloudEncoding::BinaryCompressed},
                                                         {"binary.ply", CloudEncoding::Binary},
                                                         {"ascii.ply", CloudEncoding::Ascii}};
  for (const auto& [name, encoding] : cases) {
    SCOPED_TRACE(name);
    const fs::path file = dir_ / name;
    write_point_cloud(cloud, file, encoding);
    const bool exact = encoding != CloudEncoding::Ascii;
    expect_same(cloud, read_point_cloud(file), exact ? 0.0f : 1e-5f);  // ascii: 7-8 digits
  }
}

TEST_F(CloudIo, WritesTheLayoutOtherToolsRead) {
  const PointCloud cloud = sample_cloud();
  write_point_cloud(cloud, dir_ / "c.pcd", CloudEncoding::Ascii);
  write_point_cloud(cloud, dir_ / "c.ply", CloudEncoding::Binary);
  std::ifstream pcd(dir_ / "c.pcd");
  std::string header, line;
  while (std::getline(pcd, line) && line.rfind("DATA", 0) != 0) header += line + "\n";
  EXPECT_NE(header.find("FIELDS x y z rgb label affordance score_2"), std::string::npos) << header;
  EXPECT_NE(header.find("POINTS 1000"), std::string::npos);
  std::ifstream ply(dir_ / "c.ply", std::ios::binary);
  header.clear();
  while (std::getline(ply, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos) << header;
  EXPECT_NE(header.find("element vertex 1000"), std::string::npos);
  EXPECT_NE(header.find("property uchar red"), std::string::npos);
  EXPECT_NE(header.find("property float affordance"), std::string::npos);
  EXPECT_EQ(header.find("element camera"), std::string::npos) << "only vertices, for MeshLab";
}

TEST_F(CloudIo, PlainCloudsAndDroppedNaNs) {
  PointCloud cloud;
  cloud.xyz.resize(3, 3);
  cloud.xyz << 0, 1, 2, 0, std::numeric_limits<float>::quiet_NaN(), 2, 1, 1, 1;
  write_point_cloud(cloud, dir_ / "plain.pcd");
  const PointCloud read = read_point_cloud(dir_ / "plain.pcd");
  EXPECT_EQ(read.size(), 2) << "the NaN point is dropped";
  EXPECT_FALSE(read.has_rgb());
  EXPECT_FALSE(read.has_instance());
  EXPECT_TRUE(read.fields.empty());
}

TEST_F(CloudIo, RejectsBadInput) {
  EXPECT_THROW((void)read_point_cloud(dir_ / "missing.pcd"), gopla::InputError);
  {
    std::ofstream(dir_ / "garbage.pcd") << "this is not a point cloud\n";
    std::ofstream(dir_ / "garbage.ply") << "ply\nformat nonsense\n";
    std::ofstream(dir_ / "cloud.xyz") << "1 2 3\n";
    std::ofstream(dir_ / "noxyz.pcd")
        << "VERSION 0.7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\n"
           "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2\n";
  }
  for (const char* name : {"garbage.pcd", "garbage.ply", "cloud.xyz", "noxyz.pcd"}) {
    try {
      (void)read_point_cloud(dir_ / name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const gopla::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos)
          << "the message names the file: " << e.what();
    }
  }
  PointCloud cloud = sample_cloud();
  EXPECT_THROW(write_point_cloud(cloud, dir_ / "out.obj"), gopla::InputError);
  cloud.set_field("bad name", Eigen::VectorXf::Zero(cloud.size()));
  EXPECT_THROW(write_point_cloud(cloud, dir_ / "out.pcd"), gopla::InputError);
  cloud = sample_cloud();
  cloud.instance(3) = -1;
  EXPECT_THROW(write_point_cloud(cloud, dir_ / "out.ply"), gopla::InputError);
  EXPECT_THROW(write_point_cloud(sample_cloud(), dir_ / "no-such-dir" / "out.pcd"), gopla::Error);
}

}  // namespace
