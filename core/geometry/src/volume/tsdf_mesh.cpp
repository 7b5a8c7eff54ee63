// Signed distance volumes from closed meshes (synthetic scenes).
//
// Why not FCL or Embree: the field is needed at every sample within the band
// of every triangle, i.e. in "each triangle's slab of half-width truncation,
// clipped to its box grown by the truncation". A direct scan of those slabs
// with an exact point-triangle distance (pruned by the distance to the
// triangle's plane) does that work without per-sample tree queries. The sign
// comes from one vertical ray per grid column: its crossings with the mesh,
// sorted, give the winding number of every sample in the column (robust: see
// vertical_crossing), which also fills the interior beyond the band with
// -truncation. Meshes are independent, so from_meshes spreads them over threads.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/error.hpp"
#include "volume/tsdf_triangle.hpp"

namespace gopla::geometry {

namespace {

void check_mesh(const Mesh& mesh, const std::string& name) {
  if (mesh.empty() || mesh.vertices.cols() == 0) throw InputError("TSDF from meshes: " + name + " is empty");
  if (!mesh.vertices.allFinite()) throw InputError("TSDF from meshes: " + name + " has a non-finite vertex");
  if (mesh.faces.minCoeff() < 0 || mesh.faces.maxCoeff() >= mesh.vertices.cols()) {
    throw InputError("TSDF from meshes: " + name + " has a face index outside its " +
                     std::to_string(mesh.vertices.cols()) + " vertices");
  }
}

detail::WeldedMesh welded_mesh(const Mesh& mesh, const Eigen::Isometry3f& T_volume_mesh,
                               const std::string& name, const FromMeshesOptions& options) {
  check_mesh(mesh, name);
  if (!T_volume_mesh.matrix().allFinite()) {
    throw InputError("TSDF from meshes: the pose of " + name + " is not finite");
  }
  detail::WeldedMesh welded = detail::weld(mesh, T_volume_mesh.cast<double>());
  if (welded.faces.empty()) throw InputError("TSDF from meshes: every face of " + name + " is degenerate");
  if (!welded.closed && !options.allow_open_meshes) {
    throw InputError(
        "TSDF from meshes: " + name +
        " is not closed (some edge is not used as often in each direction, e.g. a hole or a flipped "
        "face), so it has no inside");
  }
  return welded;
}

struct Crossing {
  int column;
  double z;
  int winding;
  bool operator<(const Crossing& other) const {
    return column != other.column ? column < other.column : z < other.z;
  }
};

// Index range [lo, hi] of the samples of one axis within [min, max]; empty if lo > hi.
void sample_range(double min, double max, float origin, float voxel, int count, int& lo, int& hi) {
  lo = std::max(0, static_cast<int>(std::ceil((min - origin) / voxel)));
  hi = std::min(count - 1, static_cast<int>(std::floor((max - origin) / voxel)));
}

// One mesh's signed distance over the samples of its box grown by the truncation.
struct MeshField {
  int lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};
  std::vector<float> values;  // x fastest over the sub-box
  [[nodiscard]] bool empty() const { return values.empty(); }
};

// Smallest distance from the samples near one triangle to it, into `distance` (sub-box).
void scan_triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                   const TsdfGrid& grid, const int lo[3], const int size[3], std::vector<float>& distance) {
  const float voxel = grid.voxel_size, truncation = grid.truncation;
  const Eigen::Vector3f box_min = a.cwiseMin(b).cwiseMin(c), box_max = a.cwiseMax(b).cwiseMax(c);
  int tlo[3], thi[3];
  for (int axis = 0; axis < 3; ++axis) {
    sample_range(box_min[axis] - truncation, box_max[axis] + truncation, grid.origin[axis], voxel,
                 grid.dims[axis], tlo[axis], thi[axis]);
    // Stay inside the mesh's sub-box: float rounding can put a triangle's
    // range one sample past it, which would index outside `distance`.
    tlo[axis] = std::max(tlo[axis], lo[axis]);
    thi[axis] = std::min(thi[axis], lo[axis] + size[axis] - 1);
    if (tlo[axis] > thi[axis]) return;
  }
  Eigen::Vector3f normal = (b - a).cross(c - a);
  const float length = normal.norm();
  const bool has_plane = length > 0;
  if (has_plane) normal /= length;
  // Walk the two minor axes of the normal; along the major one only the slab |n.(p - a)| <= truncation.
  int major = 0;
  if (has_plane) normal.cwiseAbs().maxCoeff(&major);
  const int u = (major + 1) % 3, w = (major + 2) % 3;
  const float offset = normal.dot(a);
  const Eigen::Vector3f centre = (a + b + c) / 3.0f;
  const float radius = std::sqrt(
      std::max({(a - centre).squaredNorm(), (b - centre).squaredNorm(), (c - centre).squaredNorm()}));
  const std::size_t stride[3] = {1, static_cast<std::size_t>(size[0]),
                                 static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1])};
  int cell[3];
  const float truncation2 = truncation * truncation;
  for (cell[w] = tlo[w]; cell[w] <= thi[w]; ++cell[w]) {
    const float pw = grid.origin[w] + voxel * static_cast<float>(cell[w]);
    const float dw = std::max({0.0f, box_min[w] - pw, pw - box_max[w]});
    for (cell[u] = tlo[u]; cell[u] <= thi[u]; ++cell[u]) {
      const float pu = grid.origin[u] + voxel * static_cast<float>(cell[u]);
      const float du = std::max({0.0f, box_min[u] - pu, pu - box_max[u]});
      // Within the truncation of the triangle's box: a rounded box, not the grown one.
      const float reach2 = truncation2 - du * du - dw * dw;
      if (reach2 < 0) continue;
      const float reach = std::sqrt(reach2);
      int first = 0, last = 0;
      sample_range(box_min[major] - reach, box_max[major] + reach, grid.origin[major], voxel,
                   grid.dims[major], first, last);
      if (has_plane) {
        const float rest = normal[u] * pu + normal[w] * pw - offset;
        float s0 = (-truncation - rest) / normal[major], s1 = (truncation - rest) / normal[major];
        if (s0 > s1) std::swap(s0, s1);
        int slab_lo = 0, slab_hi = 0;
        sample_range(s0, s1, grid.origin[major], voxel, grid.dims[major], slab_lo, slab_hi);
        first = std::max(first, slab_lo), last = std::min(last, slab_hi);
      }
      first = std::max(first, tlo[major]), last = std::min(last, thi[major]);
      for (cell[major] = first; cell[major] <= last; ++cell[major]) {
        const Eigen::Vector3f p =
            grid.origin + voxel * Eigen::Vector3f(static_cast<float>(cell[0]), static_cast<float>(cell[1]),
                                                  static_cast<float>(cell[2]));
        float& best = distance[(cell[0] - lo[0]) * stride[0] + (cell[1] - lo[1]) * stride[1] +
                               (cell[2] - lo[2]) * stride[2]];
        // Two cheap lower bounds first: the distance to the plane and to the bounding sphere.
        if (has_plane && std::abs(normal.dot(p) - offset) >= best) continue;
        const float reach_sphere = best + radius;
        if ((p - centre).squaredNorm() >= reach_sphere * reach_sphere) continue;
        const float d2 = detail::point_triangle_distance2(p, a, b, c);
        if (d2 < best * best) best = std::sqrt(d2);
      }
    }
  }
}

MeshField mesh_field(const detail::WeldedMesh& welded, const TsdfGrid& grid) {
  const float voxel = grid.voxel_size, truncation = grid.truncation;
  const Eigen::Vector3f& origin = grid.origin;
  MeshField field;
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& v : welded.vertices) bounds.extend(v);
  for (int a = 0; a < 3; ++a) {
    sample_range(bounds.min()[a] - truncation, bounds.max()[a] + truncation, origin[a], voxel, grid.dims[a],
                 field.lo[a], field.hi[a]);
    if (field.lo[a] > field.hi[a]) return field;  // wholly outside the grid, band included
  }
  const int* lo = field.lo;
  const int size[3] = {field.hi[0] - lo[0] + 1, field.hi[1] - lo[1] + 1, field.hi[2] - lo[2] + 1};
  const std::size_t count = static_cast<std::size_t>(size[0]) * size[1] * size[2];

  // Unsigned distance within the band of each triangle.
  std::vector<float> distance(count, truncation);
  for (const Eigen::Vector3i& face : welded.faces) {
    scan_triangle(welded.vertices[face[0]].cast<float>(), welded.vertices[face[1]].cast<float>(),
                  welded.vertices[face[2]].cast<float>(), grid, lo, size, distance);
  }

  // Inside / outside per column, from the sorted crossings of the vertical line.
  std::vector<int> winding(count, 0);
  if (welded.closed) {
    std::vector<Crossing> crossings;
    for (const Eigen::Vector3i& face : welded.faces) {
      const Eigen::Vector3d& a = welded.vertices[face[0]];
      const Eigen::Vector3d& b = welded.vertices[face[1]];
      const Eigen::Vector3d& c = welded.vertices[face[2]];
      int ilo = 0, ihi = 0, jlo = 0, jhi = 0;
      sample_range(std::min({a.x(), b.x(), c.x()}), std::max({a.x(), b.x(), c.x()}), origin.x(), voxel,
                   grid.dims.x(), ilo, ihi);
      sample_range(std::min({a.y(), b.y(), c.y()}), std::max({a.y(), b.y(), c.y()}), origin.y(), voxel,
                   grid.dims.y(), jlo, jhi);
      ilo = std::max(ilo, lo[0]), ihi = std::min(ihi, field.hi[0]);
      jlo = std::max(jlo, lo[1]), jhi = std::min(jhi, field.hi[1]);
      for (int j = jlo; j <= jhi; ++j) {
        for (int i = ilo; i <= ihi; ++i) {
          const double px = static_cast<double>(origin.x()) + static_cast<double>(i) * voxel;
          const double py = static_cast<double>(origin.y()) + static_cast<double>(j) * voxel;
          double z = 0;
          int w = 0;
          if (detail::vertical_crossing(welded.vertices, face, px, py, z, w)) {
            crossings.push_back({(j - lo[1]) * size[0] + (i - lo[0]), z, w});
          }
        }
      }
    }
    std::sort(crossings.begin(), crossings.end());
    const std::size_t layer = static_cast<std::size_t>(size[0]) * size[1];
    for (std::size_t first = 0; first < crossings.size();) {
      const int column = crossings[first].column;
      std::size_t next = first;
      int sum = 0;
      for (int k = lo[2]; k <= field.hi[2]; ++k) {
        const double z = static_cast<double>(origin.z()) + static_cast<double>(k) * voxel;
        while (next < crossings.size() && crossings[next].column == column && crossings[next].z < z) {
          sum += crossings[next++].winding;
        }
        winding[static_cast<std::size_t>(k - lo[2]) * layer + static_cast<std::size_t>(column)] = sum;
      }
      while (next < crossings.size() && crossings[next].column == column) ++next;
      first = next;
    }
  }

  field.values.resize(count);
  for (std::size_t l = 0; l < count; ++l) {
    const float d = std::min(distance[l], truncation);
    field.values[l] = winding[l] != 0 ? -d : d;
  }
  return field;
}

}  // namespace

void TsdfVolume::merge_field(const int lo[3], const int hi[3], const std::vector<float>& field) {
  std::size_t l = 0;
  for (int k = lo[2]; k <= hi[2]; ++k) {
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const std::size_t row = index(0, j, k);
      for (int i = lo[0]; i <= hi[0]; ++i, ++l) {
        // Union: the minimum (exact outside the meshes, a bound inside overlaps).
        values_[row + i] = std::min(values_[row + i], field[l]);
        weights_[row + i] = std::max(weights_[row + i], 1.0f);
      }
    }
  }
}

TsdfVolume TsdfVolume::from_meshes(const TsdfGrid& grid, const std::vector<Mesh>& meshes,
                                   const std::vector<Eigen::Isometry3f>& poses,
                                   const FromMeshesOptions& options) {
  if (meshes.size() != poses.size()) {
    throw InputError("TSDF from meshes: " + std::to_string(meshes.size()) + " meshes but " +
                     std::to_string(poses.size()) + " poses");
  }
  TsdfVolume volume(grid);
  std::vector<detail::WeldedMesh> welded;
  welded.reserve(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    welded.push_back(welded_mesh(meshes[m], poses[m], "mesh " + std::to_string(m), options));
  }

  std::atomic<std::size_t> next{0};
  std::mutex merging;
  std::exception_ptr failure;
  const auto work = [&] {
    try {
      for (std::size_t m = next++; m < welded.size(); m = next++) {
        const MeshField field = mesh_field(welded[m], volume.grid_);
        if (field.empty()) continue;
        const std::lock_guard<std::mutex> lock(merging);
        volume.merge_field(field.lo, field.hi, field.values);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(merging);
      failure = std::current_exception();
    }
  };
  const int threads =
      std::clamp(options.threads, 1, static_cast<int>(std::max<std::size_t>(1, meshes.size())));
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work);
  work();
  for (std::thread& worker : workers) worker.join();
  if (failure) std::rethrow_exception(failure);
  std::fill(volume.weights_.begin(), volume.weights_.end(),
            1.0f);  // every sample is known in a synthetic scene
  return volume;
}

void TsdfVolume::add_mesh(const Mesh& mesh, const Eigen::Isometry3f& T_volume_mesh,
                          const FromMeshesOptions& options) {
  const MeshField field = mesh_field(welded_mesh(mesh, T_volume_mesh, "the mesh", options), grid_);
  if (!field.empty()) merge_field(field.lo, field.hi, field.values);
}

}  // namespace gopla::geometry
