#include "mesh/procedural_shapes.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry::detail {
namespace {

// Faces between consecutive rings of `segments` vertices each; a ring given
// as a single index is a pole. The winding is consistent across all pairs
// (orient_outward fixes the global sign).
struct RingMesher {
  int segments;
  std::vector<Eigen::Vector3i> faces;

  void join(int a, bool a_pole, int b, bool b_pole) {
    for (int j = 0; j < segments; ++j) {
      const int j1 = (j + 1) % segments;
      if (a_pole) {
        faces.emplace_back(a, b + j1, b + j);
      } else if (b_pole) {
        faces.emplace_back(a + j, a + j1, b);
      } else {
        faces.emplace_back(a + j, a + j1, b + j1);
        faces.emplace_back(a + j, b + j1, b + j);
      }
    }
  }
};

Mesh to_mesh(const std::vector<Vec3>& vertices, const std::vector<Eigen::Vector3i>& faces) {
  Mesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i)
    mesh.vertices.col(static_cast<Eigen::Index>(i)) = vertices[i];
  mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.faces.col(static_cast<Eigen::Index>(f)) = faces[f];
  orient_outward(mesh);
  return mesh;
}

void add_ring(std::vector<Vec3>& vertices, float r, float z, int segments) {
  for (int j = 0; j < segments; ++j) {
    const float phi = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(segments);
    vertices.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
}

}  // namespace

Mesh lathe(const std::vector<Vec2>& profile, int segments) {
  if (profile.size() < 3 || profile.front().x() != 0.0f || profile.back().x() != 0.0f) {
    throw InputError("lathe: the profile needs at least three points, the first and last on the axis");
  }
  segments = std::max(segments, 3);
  std::vector<Vec3> vertices;
  RingMesher mesher{segments, {}};
  vertices.emplace_back(0.0f, 0.0f, profile.front().y());
  int previous = 0;
  bool previous_pole = true;
  for (std::size_t i = 1; i + 1 < profile.size(); ++i) {
    const int start = static_cast<int>(vertices.size());
    add_ring(vertices, std::max(profile[i].x(), 1e-6f), profile[i].y(), segments);
    mesher.join(previous, previous_pole, start, false);
    previous = start;
    previous_pole = false;
  }
  const int pole = static_cast<int>(vertices.size());
  vertices.emplace_back(0.0f, 0.0f, profile.back().y());
  mesher.join(previous, false, pole, true);
  return to_mesh(vertices, mesher.faces);
}

Mesh lathe_ring(const std::vector<Vec2>& loop, int segments) {
  if (loop.size() < 3) throw Error("lathe_ring: the loop needs at least three points");
  segments = std::max(segments, 3);
  std::vector<Vec3> vertices;
  RingMesher mesher{segments, {}};
  for (const Vec2& p : loop) add_ring(vertices, std::max(p.x(), 1e-6f), p.y(), segments);
  const int n = static_cast<int>(loop.size());
  for (int i = 0; i < n; ++i) mesher.join(i * segments, false, ((i + 1) % n) * segments, false);
  return to_mesh(vertices, mesher.faces);
}

Mesh vessel(const std::vector<Vec2>& outer, float wall, float floor, int segments) {
  if (outer.size() < 2) throw Error("vessel: the outer profile needs at least two points");
  const std::size_t n = outer.size();
  // Inner surface: the outer one offset along its inward normal.
  std::vector<Vec2> inner(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 tangent = (outer[std::min(i + 1, n - 1)] - outer[i == 0 ? 0 : i - 1]).normalized();
    const Vec2 outward(tangent.y(), -tangent.x());
    inner[i] = outer[i] - wall * outward;
  }
  inner[n - 1] = Vec2(outer[n - 1].x() - wall, outer[n - 1].y());  // flat rim
  std::vector<Vec2> profile{Vec2(0.0f, outer.front().y())};
  profile.insert(profile.end(), outer.begin(), outer.end());
  // Down the inner wall to the floor.
  for (std::size_t k = n; k-- > 0;) {
    const Vec2 p(std::max(inner[k].x(), 0.5f * wall), inner[k].y());
    if (p.y() > floor) {
      profile.push_back(p);
      continue;
    }
    if (k + 1 < n) {  // where the inner wall crosses the floor
      const Vec2 q(std::max(inner[k + 1].x(), 0.5f * wall), inner[k + 1].y());
      const float t = (q.y() - floor) / std::max(q.y() - p.y(), 1e-9f);
      profile.emplace_back(q.x() + t * (p.x() - q.x()), floor);
    }
    break;
  }
  profile.emplace_back(0.0f, std::max(floor, profile.back().y()));
  return lathe(profile, segments);
}

Mesh cylinder(float radius, float z0, float z1, int segments) {
  return lathe({Vec2(0, z0), Vec2(radius, z0), Vec2(radius, z1), Vec2(0, z1)}, segments);
}

Mesh bevelled_cylinder(float radius, float z0, float z1, float bevel, int segments) {
  bevel = std::min({bevel, 0.45f * radius, 0.45f * (z1 - z0)});
  return lathe({Vec2(0, z0), Vec2(radius - bevel, z0), Vec2(radius, z0 + bevel), Vec2(radius, z1 - bevel),
                Vec2(radius - bevel, z1), Vec2(0, z1)},
               segments);
}

Mesh ellipsoid(const Vec3& radii, int segments) {
  segments = std::max(segments, 4);
  const int rings = std::max(segments / 2, 2);
  std::vector<Vec2> profile;
  for (int i = 0; i <= rings; ++i) {
    const float theta = kPi * static_cast<float>(i) / static_cast<float>(rings);
    profile.emplace_back(i == 0 || i == rings ? 0.0f : std::sin(theta), -std::cos(theta));
  }
  Mesh mesh = lathe(profile, segments);
  return std::move(scale(mesh, radii));
}

Mesh box(const Vec3& min, const Vec3& max) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) {
    v.emplace_back((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(), (i & 4) ? max.z() : min.z());
  }
  // Outward faces of the unit cube with corners numbered by bits (x, y, z).
  const std::vector<Eigen::Vector3i> f{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return to_mesh(v, f);
}

Mesh prism(const std::vector<Vec2>& polygon, float z0, float z1) {
  const int n = static_cast<int>(polygon.size());
  if (n < 3) throw Error("prism: the polygon needs at least three points");
  std::vector<Vec3> v;
  for (const Vec2& p : polygon) v.emplace_back(p.x(), p.y(), z0);
  for (const Vec2& p : polygon) v.emplace_back(p.x(), p.y(), z1);
  std::vector<Eigen::Vector3i> f;
  for (int i = 1; i + 1 < n; ++i) {
    f.emplace_back(0, i + 1, i);
    f.emplace_back(n, n + i, n + i + 1);
  }
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n;
    f.emplace_back(i, i1, n + i1);
    f.emplace_back(i, n + i1, n + i);
  }
  return to_mesh(v, f);
}

Mesh tube(const std::vector<Vec3>& path, float radius, int segments) {
  const std::size_t m = path.size();
  if (m < 2) throw Error("tube: the path needs at least two points");
  segments = std::max(segments, 3);
  std::vector<Vec3> tangents(m);
  for (std::size_t k = 0; k < m; ++k) {
    tangents[k] = (path[std::min(k + 1, m - 1)] - path[k == 0 ? 0 : k - 1]).normalized();
  }
  // Rotation-minimising frames (projection of the previous normal).
  Vec3 normal = tangents[0].unitOrthogonal();
  std::vector<Vec3> vertices;
  RingMesher mesher{segments, {}};
  vertices.push_back(path.front());
  int previous = 0;
  bool previous_pole = true;
  for (std::size_t k = 0; k < m; ++k) {
    normal = (normal - normal.dot(tangents[k]) * tangents[k]).normalized();
    const Vec3 binormal = tangents[k].cross(normal);
    const int start = static_cast<int>(vertices.size());
    for (int j = 0; j < segments; ++j) {
      const float phi = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(segments);
      vertices.push_back(path[k] + radius * (std::cos(phi) * normal + std::sin(phi) * binormal));
    }
    mesher.join(previous, previous_pole, start, false);
    previous = start;
    previous_pole = false;
  }
  const int pole = static_cast<int>(vertices.size());
  vertices.push_back(path.back());
  mesher.join(previous, false, pole, true);
  return to_mesh(vertices, mesher.faces);
}

std::vector<Vec2> rounded_rectangle(float sx, float sy, float radius, int corner_segments) {
  radius = std::clamp(radius, 0.0f, 0.5f * std::min(sx, sy) * 0.999f);
  const float hx = 0.5f * sx - radius, hy = 0.5f * sy - radius;
  const Vec2 centres[4] = {{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
  std::vector<Vec2> out;
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k <= corner_segments; ++k) {
      const float a =
          (static_cast<float>(c) - 1.0f + static_cast<float>(k) / static_cast<float>(corner_segments)) *
          0.5f * kPi;
      out.push_back(centres[c] + radius * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return out;
}

std::vector<Vec2> ellipse_outline(float rx, float ry, int segments) {
  std::vector<Vec2> out;
  for (int j = 0; j < segments; ++j) {
    const float a = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(segments);
    out.emplace_back(rx * std::cos(a), ry * std::sin(a));
  }
  return out;
}

std::vector<Vec2> curve(const std::function<Vec2(float)>& at, int steps) {
  std::vector<Vec2> out;
  for (int i = 0; i <= steps; ++i) out.push_back(at(static_cast<float>(i) / static_cast<float>(steps)));
  return out;
}

Eigen::Matrix3f rot_x(float angle) {
  return Eigen::AngleAxisf(angle, Vec3::UnitX()).toRotationMatrix();
}
Eigen::Matrix3f rot_y(float angle) {
  return Eigen::AngleAxisf(angle, Vec3::UnitY()).toRotationMatrix();
}
Eigen::Matrix3f rot_z(float angle) {
  return Eigen::AngleAxisf(angle, Vec3::UnitZ()).toRotationMatrix();
}

Mesh& translate(Mesh& mesh, const Vec3& offset) {
  mesh.vertices.colwise() += offset;
  return mesh;
}

Mesh& scale(Mesh& mesh, const Vec3& factors) {
  mesh.vertices = factors.asDiagonal() * mesh.vertices;
  return mesh;
}

Mesh& rotate(Mesh& mesh, const Eigen::Matrix3f& rotation) {
  mesh.vertices = rotation * mesh.vertices;
  return mesh;
}

Mesh&& translated(Mesh&& mesh, const Vec3& offset) {
  return std::move(translate(mesh, offset));
}

Mesh& paint(Mesh& mesh, const Colour& colour) {
  mesh.rgb = colour;
  mesh.vertex_rgb.resize(3, mesh.vertices.cols());
  mesh.vertex_rgb.colwise() = colour;
  return mesh;
}

Mesh&& painted(Mesh&& mesh, const Colour& colour) {
  return std::move(paint(mesh, colour));
}

Mesh combine(std::vector<Mesh> parts) {
  if (parts.empty()) return {};
  Mesh out = std::move(parts.front());
  for (std::size_t i = 1; i < parts.size(); ++i) out.append(parts[i]);
  return out;
}

void orient_outward(Mesh& mesh) {
  if (signed_volume(mesh) < 0) mesh.faces.row(1).swap(mesh.faces.row(2));
}

Mesh finish(Mesh mesh, const SizeRange& range) {
  mesh = rest_on_ground(std::move(mesh));
  const Vec3 size = mesh.bounds().sizes();
  Vec3 factors = Vec3::Ones();
  for (int k = 0; k < 3; ++k) {
    if (size[k] > 0) factors[k] = std::clamp(size[k], range.min[k], range.max[k]) / size[k];
  }
  if (!factors.isOnes()) {
    scale(mesh, factors);
    mesh = rest_on_ground(std::move(mesh));
  }
  return mesh;
}

Colour pick(RandomDraw& draw, std::initializer_list<Colour> palette) {
  const int i = draw.integer(0, static_cast<int>(palette.size()) - 1);
  return *(palette.begin() + i);
}

Colour vary(RandomDraw& draw, const Colour& base, int spread) {
  Colour out;
  for (int c = 0; c < 3; ++c)
    out[c] = static_cast<std::uint8_t>(std::clamp(base[c] + draw.integer(-spread, spread), 0, 255));
  return out;
}

}  // namespace gopla::geometry::detail
