// Private helpers of the TSDF and collision code: exact point-triangle
// distance, watertight crossings of vertical rays with triangles (for inside /
// outside by winding number), and vertex welding.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gopla/types/mesh.hpp"

namespace gopla::geometry::detail {

// Squared distance from p to triangle abc (Ericson, Real-Time Collision
// Detection §5.1.5: Voronoi regions of the closest feature).
inline float point_triangle_distance2(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                                      const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - (d1 / (d1 - d3)) * ab).squaredNorm();
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - (d2 / (d2 - d6)) * ac).squaredNorm();
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)).squaredNorm();
  }
  const float denom = 1.0f / (va + vb + vc);
  return (ap - (vb * denom) * ab - (vc * denom) * ac).squaredNorm();
}

// A closed mesh with identical positions merged, so that shared edges share
// vertex indices (files often split vertices at texture seams).
struct WeldedMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;  // degenerate faces (repeated index) dropped
  bool closed = false;                 // every edge used as often in each direction
};
[[nodiscard]] WeldedMesh weld(const Mesh& mesh, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity());

// Does the vertical line through (px, py) cross triangle (ia, ib, ic)? The test
// is exact up to rounding and consistent between the two triangles of a shared
// edge (each edge is evaluated in a canonical vertex order, ties broken by a
// symbolic perturbation of the line), so a closed mesh is crossed a consistent
// number of times. On a crossing, `z` is the height of the hit and `winding` is
// +1 where the triangle faces down (the upward line enters the solid), -1 up.
[[nodiscard]] bool vertical_crossing(const std::vector<Eigen::Vector3d>& v, const Eigen::Vector3i& face,
                                     double px, double py, double& z, int& winding);

// Winding number of a closed welded mesh around p (non-zero = inside), by the
// crossings of the upward vertical ray from p.
[[nodiscard]] int winding_number(const WeldedMesh& mesh, const Eigen::Vector3d& p);

}  // namespace gopla::geometry::detail
