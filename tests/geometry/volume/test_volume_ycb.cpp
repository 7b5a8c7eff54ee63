// Real scanned meshes (YCB, ../shared/data/meshes/ycb): every one gives a
// signed field whose inside has the mesh's own volume (no sign leaks), whose
// zero level passes through the vertices, and a closed collision mesh.
#include <gtest/gtest.h>

#include <filesystem>

#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/tsdf.hpp"

namespace gopla::geometry {
namespace {

const std::filesystem::path kYcb = std::filesystem::path(GOPLA_SHARED_DATA) / "meshes" / "ycb";

// Enclosed volume by the divergence theorem (faces counter-clockwise from outside).
double enclosed_volume(const Mesh& mesh) {
  double volume = 0;
  for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)).cast<double>();
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)).cast<double>();
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)).cast<double>();
    volume += a.dot(b.cross(c)) / 6;
  }
  return volume;
}

TEST(YcbVolumes, SignedFieldsAndCollisionMeshes) {
  if (!std::filesystem::is_directory(kYcb)) {
    GTEST_SKIP() << "no YCB meshes at " << kYcb << " (shared data absent)";
  }
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kYcb)) {
    const std::filesystem::path file = entry.path() / "mesh.obj";
    if (!std::filesystem::exists(file)) continue;
    SCOPED_TRACE(file.string());
    const Mesh mesh = load_mesh(file, [](const std::string&) {});
    const float voxel = 0.002f, truncation = 0.006f;
    const TsdfVolume volume =
        TsdfVolume::from_meshes(TsdfGrid::covering(mesh.bounds(), voxel, truncation, truncation), {mesh},
                                {Eigen::Isometry3f::Identity()});

    // Negative samples times the voxel volume: within the sampling error of thin
    // walls (measured at most 4.2 %); a leaked streak of wrong sign would show.
    long inside = 0;
    for (const float value : volume.values()) inside += value < 0 ? 1 : 0;
    const double expected = enclosed_volume(mesh);
    EXPECT_GT(expected, 1e-6);
    EXPECT_NEAR(static_cast<double>(inside) * voxel * voxel * voxel / expected, 1.0, 0.06);
    Eigen::VectorXf at_vertices;
    volume.query(mesh.vertices, at_vertices);
    EXPECT_LT(at_vertices.cwiseAbs().maxCoeff(), 0.6f * voxel);
    EXPECT_FLOAT_EQ(volume.values().front(), truncation);  // a corner of the grown box is free
    EXPECT_FLOAT_EQ(volume.values().back(), truncation);

    const CollisionMesh collision(mesh);
    EXPECT_TRUE(collision.closed());
    CollisionWorld world;
    world.add_mesh(collision, Eigen::Isometry3d::Identity(), 1);
    const double width = mesh.bounds().sizes().x();
    Eigen::Isometry3d overlapping = Eigen::Isometry3d::Identity(), apart = Eigen::Isometry3d::Identity();
    overlapping.translation().x() = 0.3 * width;
    apart.translation().x() = width + 0.01;
    EXPECT_EQ(world.collides(collision, {overlapping, apart}), (std::vector<bool>{true, false}));
    EXPECT_GE(world.distances(collision, {apart})[0], 0.01 - 1e-6);
    ++count;
  }
  EXPECT_EQ(count, 10);
}

}  // namespace
}  // namespace gopla::geometry
