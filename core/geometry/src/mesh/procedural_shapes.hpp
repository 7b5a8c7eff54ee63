// Closed building blocks of the procedural mesh library: surfaces of
// revolution (solid or with a wall), boxes, extruded convex polygons, swept
// tubes; transforms and colours. Every builder returns a closed mesh with
// outward (counter-clockwise) faces. Private to the geometry library.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/procedural.hpp"
#include "gopla/types/mesh.hpp"
#include "mesh/procedural_random.hpp"

namespace gopla::geometry::detail {

using Vec2 = Eigen::Vector2f;  // (r, z) in profiles, (x, y) in polygons
using Vec3 = Eigen::Vector3f;
using Colour = Eigen::Matrix<std::uint8_t, 3, 1>;

inline constexpr float kPi = 3.14159265358979323846f;

// --- builders ---------------------------------------------------------------
// Revolution about z of a profile whose first and last points lie on the axis.
Mesh lathe(const std::vector<Vec2>& profile, int segments);
// Revolution of a closed loop of (r > 0, z) points: a ring (genus 1).
Mesh lathe_ring(const std::vector<Vec2>& loop, int segments);
// A vessel: the outer profile from the bottom edge (r > 0, z = 0) up to the
// rim, a wall `wall` thick (offset along the inward normal) and a floor
// `floor` thick; solid between the two surfaces, open at the top.
Mesh vessel(const std::vector<Vec2>& outer, float wall, float floor, int segments);
Mesh cylinder(float radius, float z0, float z1, int segments);
// A cylinder or cone frustum with rounded-off (bevelled) rims.
Mesh bevelled_cylinder(float radius, float z0, float z1, float bevel, int segments);
Mesh ellipsoid(const Vec3& radii, int segments);  // centred at the origin
Mesh box(const Vec3& min, const Vec3& max);
// Convex polygon (counter-clockwise in x, y) extruded from z0 to z1.
Mesh prism(const std::vector<Vec2>& polygon, float z0, float z1);
// A tube of circular section along a path (at least two points), capped at both ends.
Mesh tube(const std::vector<Vec3>& path, float radius, int segments);

// --- 2D outlines ------------------------------------------------------------
std::vector<Vec2> rounded_rectangle(float sx, float sy, float radius, int corner_segments = 4);
std::vector<Vec2> ellipse_outline(float rx, float ry, int segments);
// Points of a profile curve r(t), z(t) for t in [0, 1] (both ends included).
std::vector<Vec2> curve(const std::function<Vec2(float)>& at, int steps);

// --- transforms and colours -------------------------------------------------
Eigen::Matrix3f rot_x(float angle);
Eigen::Matrix3f rot_y(float angle);
Eigen::Matrix3f rot_z(float angle);
Mesh& translate(Mesh& mesh, const Vec3& offset);
Mesh& scale(Mesh& mesh, const Vec3& factors);  // positive factors only (keeps the orientation)
Mesh& rotate(Mesh& mesh, const Eigen::Matrix3f& rotation);
Mesh&& translated(Mesh&& mesh, const Vec3& offset);
Mesh& paint(Mesh& mesh, const Colour& colour);  // uniform colour, also as vertex colours
Mesh&& painted(Mesh&& mesh, const Colour& colour);
// Appends closed parts into one mesh (a union of closed components is closed).
Mesh combine(std::vector<Mesh> parts);
// Flips every face when the enclosed volume is negative.
void orient_outward(Mesh& mesh);
// Rests on z = 0, centred in x and y; an axis outside the range is scaled into it.
Mesh finish(Mesh mesh, const SizeRange& range);

inline Colour rgb(int r, int g, int b) {
  return Colour(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b));
}
Colour pick(RandomDraw& draw, std::initializer_list<Colour> palette);
// A colour near `base` (each channel +- spread).
Colour vary(RandomDraw& draw, const Colour& base, int spread = 12);

// --- the category table -----------------------------------------------------
struct CategoryBuilder {
  ProceduralCategory info;
  // Builds one instance from the draws; the result is passed through finish().
  std::function<Mesh(RandomDraw&, const SizeRange&)> build;
};

inline SizeRange size_range(float x0, float y0, float z0, float x1, float y1, float z1) {
  return {Vec3(x0, y0, z0), Vec3(x1, y1, z1)};
}

// One function per family of shapes (procedural_<family>.cpp).
void add_tableware(std::vector<CategoryBuilder>& table);
void add_containers(std::vector<CategoryBuilder>& table);
void add_electronics(std::vector<CategoryBuilder>& table);
void add_stationery(std::vector<CategoryBuilder>& table);
void add_household(std::vector<CategoryBuilder>& table);

}  // namespace gopla::geometry::detail
