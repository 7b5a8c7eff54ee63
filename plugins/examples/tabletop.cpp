#include "tabletop.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace gopla::plugins::examples {

std::array<Eigen::Vector2d, 4> footprint_corners(const Eigen::Vector2d& center, const Eigen::Vector2d& size,
                                                 double yaw) {
  const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d ay(-std::sin(yaw), std::cos(yaw));
  const Eigen::Vector2d hx = ax * size.x() / 2;
  const Eigen::Vector2d hy = ay * size.y() / 2;
  return {center - hx - hy, center + hx - hy, center + hx + hy, center - hx + hy};
}

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

double overlap_area(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b) {
  // Sutherland–Hodgman: clip polygon a by each edge of b.
  std::vector<Eigen::Vector2d> poly(a.begin(), a.end());
  for (std::size_t e = 0; e < 4 && !poly.empty(); ++e) {
    const Eigen::Vector2d p = b[e];
    const Eigen::Vector2d q = b[(e + 1) % 4];
    auto inside = [&](const Eigen::Vector2d& v) { return cross(q - p, v - p) >= 0; };
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d cur = poly[i];
      const Eigen::Vector2d prev = poly[(i + poly.size() - 1) % poly.size()];
      const bool in_cur = inside(cur);
      const bool in_prev = inside(prev);
      if (in_cur != in_prev) {
        const Eigen::Vector2d d = cur - prev;
        const double t = cross(q - p, p - prev) / cross(q - p, d);
        out.push_back(prev + t * d);
      }
      if (in_cur) out.push_back(cur);
    }
    poly = std::move(out);
  }
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) area += cross(poly[i], poly[(i + 1) % poly.size()]);
  return std::abs(area) / 2;
}

Eigen::Vector3d object_size(const Request& request) {
  if (auto it = request.options.find("object_size"); it != request.options.end()) {
    std::stringstream in(it->second);
    Eigen::Vector3d size;
    char comma = 0;
    if ((in >> size.x() >> comma >> size.y() >> comma >> size.z()) && (size.array() > 0).all()) return size;
    throw InputError("request option object_size='" + it->second +
                     "' is not three positive sizes 'x,y,z' in metres");
  }
  static const std::map<std::string, Eigen::Vector3d> typical{
      {"mug", {0.10, 0.10, 0.10}},      {"bottle", {0.08, 0.08, 0.20}}, {"bowl", {0.15, 0.15, 0.08}},
      {"keyboard", {0.40, 0.20, 0.05}}, {"laptop", {0.40, 0.30, 0.30}}, {"monitor", {0.50, 0.15, 0.40}},
      {"phone", {0.09, 0.16, 0.02}},    {"book", {0.15, 0.25, 0.05}},   {"pen", {0.015, 0.18, 0.015}},
      {"cup", {0.08, 0.08, 0.10}},      {"plate", {0.25, 0.25, 0.02}},  {"mouse", {0.07, 0.11, 0.04}}};
  if (auto it = typical.find(request.object); it != typical.end()) return it->second;
  std::string known;
  for (const auto& [name, size] : typical) known += (known.empty() ? "" : ", ") + name;
  throw InputError("object '" + request.object + "': the example plugins know no size for it (known: " +
                   known + "); set the request option object_size: 'x,y,z'");
}

}  // namespace gopla::plugins::examples
